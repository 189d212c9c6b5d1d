/**
 * @file   vtkPQArrayNames.h
 * @brief  the names of the arrays pqmesh's stages write and read (Documentation/conventions.md)
 *
 * One constant per name, equal to its value, for Filters, Rendering, Apps and Testing, so that a
 * name is spelled once. Not wrapped for Python (NOWRAP_HEADERS: VTK 9.1's wrappers export no
 * namespace constants); the Python package's `pqmesh.names` holds the same names, generated from
 * this file. The comment after each says where it lives and what it holds.
 */
#ifndef vtkPQArrayNames_h
#define vtkPQArrayNames_h

namespace pqmesh
{
namespace names
{

// The validator's field data (passed on by stages 1 and 2): the surface's counts and figures
/// Point, 3: per-vertex unit normals (the validator's, then stage 1's; R's too).
inline constexpr const char* Normals = "Normals";
/// Field, int.
inline constexpr const char* NumberOfEdges = "NumberOfEdges";
/// Field, int.
inline constexpr const char* NumberOfComponents = "NumberOfComponents";
/// Field, int (also stage 5: the quad mesh's).
inline constexpr const char* NumberOfBoundaryLoops = "NumberOfBoundaryLoops";
/// Field, int.
inline constexpr const char* NumberOfBoundaryEdges = "NumberOfBoundaryEdges";
/// Field, double.
inline constexpr const char* MeanEdgeLength = "MeanEdgeLength";
/// Field, int (also stage 5: the quad mesh's).
inline constexpr const char* EulerCharacteristic = "EulerCharacteristic";
/// Field, int per component.
inline constexpr const char* ComponentGenus = "ComponentGenus";
/// Field, int per component.
inline constexpr const char* ComponentBoundaryLoops = "ComponentBoundaryLoops";
/// Field, int per component.
inline constexpr const char* ComponentEulerCharacteristic = "ComponentEulerCharacteristic";

// Stage 1: the curvature tensor (vtkPQCurvatureTensor)
/// Point, 2: k1 >= k2.
inline constexpr const char* PrincipalCurvatures = "PrincipalCurvatures";
/// Point, 3.
inline constexpr const char* PrincipalDirection1 = "PrincipalDirection1";
/// Point, 3.
inline constexpr const char* PrincipalDirection2 = "PrincipalDirection2";
/// Point, 6: XX YY ZZ XY YZ XZ of the shape operator.
inline constexpr const char* CurvatureTensor = "CurvatureTensor";
/// Point, int.
inline constexpr const char* CurvatureValid = "CurvatureValid";
/// Point, int: CurvatureFlag bits.
inline constexpr const char* CurvatureFlags = "CurvatureFlags";
/// Point, double.
inline constexpr const char* CurvatureDiagnostic = "CurvatureDiagnostic";
/// Field, string.
inline constexpr const char* CurvatureMethod = "CurvatureMethod";
/// Field, 4 doubles: k1 min, max, k2 min, max.
inline constexpr const char* CurvatureRange = "CurvatureRange";
/// Field, int.
inline constexpr const char* NumberOfInvalidCurvatures = "NumberOfInvalidCurvatures";
/// Field, double: the input's estimated noise, in mean edge lengths (Curvature/NoiseEstimation.h).
inline constexpr const char* NoiseLevel = "NoiseLevel";
/// Field, double: the radius each vertex's curvature estimate depends on, model units
/// (CurvatureChoice::Scale).
inline constexpr const char* CurvatureScale = "CurvatureScale";
/// Field, string: why the method ran (CurvatureChoiceReason: "requested", "clean input", ...).
inline constexpr const char* CurvatureChoice = "CurvatureChoice";

// Stage 2: relative curvature (vtkPQRelativeCurvature) and R (vtkPQRelativeSphere)
/// Point, 2: k1R >= k2R.
inline constexpr const char* RelativeCurvatures = "RelativeCurvatures";
/// Point, 3.
inline constexpr const char* RelativeDirection1 = "RelativeDirection1";
/// Point, 3.
inline constexpr const char* RelativeDirection2 = "RelativeDirection2";
/// Point, 3: the point of R with the same normal.
inline constexpr const char* RelativeGaussImage = "RelativeGaussImage";
/// Point, double: degrees between e1R and e2R.
inline constexpr const char* RelativeAngle = "RelativeAngle";
/// Point, int.
inline constexpr const char* RelativeValid = "RelativeValid";
/// Field, string: R's description.
inline constexpr const char* RelativeSphere = "RelativeSphere";
/// Field, int.
inline constexpr const char* NumberOfNonConvexNormals = "NumberOfNonConvexNormals";
/// Field, double.
inline constexpr const char* SmallestRelativeAngle = "SmallestRelativeAngle";
/// Field, double.
inline constexpr const char* MinimumAngleBound = "MinimumAngleBound";
/// Field, double.
inline constexpr const char* MinimumPrincipalRadius = "MinimumPrincipalRadius";
/// Field, double.
inline constexpr const char* MaximumRadiusRatio = "MaximumRadiusRatio";
/// Point, 2: R's principal radii (vtkPQRelativeSphere::Tessellate).
inline constexpr const char* PrincipalRadii = "PrincipalRadii";

// Stage 3: umbilics (vtkPQUmbilicDetector; output 0 points, output 1 the regions' faces)
/// Point, int: 1 wedge, 2 trisector, 0 not generic.
inline constexpr const char* UmbilicType = "UmbilicType";
/// Point, double: +-1/2.
inline constexpr const char* UmbilicIndex = "UmbilicIndex";
/// Point, int: the input face a point lies on (umbilics, line points, quad vertices);.
inline constexpr const char* FaceId = "FaceId";
// cell, int on the regions
/// Point, int: the number of separatrix directions.
inline constexpr const char* Separatrices = "Separatrices";
/// Point, 9: three directions.
inline constexpr const char* SeparatrixDirections = "SeparatrixDirections";
/// Point, 3.
inline constexpr const char* Barycentric = "Barycentric";
/// Point, int: added by hand.
inline constexpr const char* Manual = "Manual";
/// Point, double.
inline constexpr const char* RelativeDelta = "RelativeDelta";
/// Point, double.
inline constexpr const char* Residual = "Residual";
/// Field, string: classical / relative.
inline constexpr const char* UmbilicField = "UmbilicField";
/// Field, int.
inline constexpr const char* NumberOfWedges = "NumberOfWedges";
/// Field, int.
inline constexpr const char* NumberOfTrisectors = "NumberOfTrisectors";
/// Field, int.
inline constexpr const char* NumberOfNotGeneric = "NumberOfNotGeneric";
/// Field, int.
inline constexpr const char* NumberOfManual = "NumberOfManual";
/// Field, double.
inline constexpr const char* IndexSum = "IndexSum";
/// Field, int.
inline constexpr const char* NumberOfRegions = "NumberOfRegions";
/// Field, int.
inline constexpr const char* NumberOfCancelledPairs = "NumberOfCancelledPairs";
/// Field, double per region.
inline constexpr const char* RegionArea = "RegionArea";
/// Field, double per region.
inline constexpr const char* RegionIndex = "RegionIndex";
/// Field, 3 per region.
inline constexpr const char* RegionCentroid = "RegionCentroid";
/// Field, 6 per pair.
inline constexpr const char* CancelledPairs = "CancelledPairs";
/// Field, int.
inline constexpr const char* NumberOfSkippedFaces = "NumberOfSkippedFaces";
/// Field, double: the distance used.
inline constexpr const char* CancellationDistance = "CancellationDistance";
/// Field, double: the area used.
inline constexpr const char* MinimumRegionArea = "MinimumRegionArea";
/// Cell, int (output 1).
inline constexpr const char* RegionId = "RegionId";

// Stage 4: curvature lines (vtkPQCurvatureLineTracer) and the conformal map
// (vtkPQConformalParameterization)
/// Cell, int: 1, 2 (on seeds: point, int, 0 for both).
inline constexpr const char* Family = "Family";
/// Cell, int.
inline constexpr const char* Level = "Level";
/// Cell, int.
inline constexpr const char* Termination = "Termination";
/// Cell, int.
inline constexpr const char* StartTermination = "StartTermination";
/// Cell, int.
inline constexpr const char* Closed = "Closed";
/// Cell, int.
inline constexpr const char* SeedType = "SeedType";
/// Cell, double.
inline constexpr const char* Length = "Length";
/// Point, 2: (u, v) in the conformal map (line points; the surface's.
inline constexpr const char* ConformalCoordinates = "ConformalCoordinates";
// vertices)
/// Field, string: classical / relative.
inline constexpr const char* LineField = "LineField";
/// Field, int.
inline constexpr const char* NumberOfFamily1Lines = "NumberOfFamily1Lines";
/// Field, int.
inline constexpr const char* NumberOfFamily2Lines = "NumberOfFamily2Lines";
/// Field, int.
inline constexpr const char* NumberOfRejectedLines = "NumberOfRejectedLines";
/// Field, double.
inline constexpr const char* UncoveredFraction1 = "UncoveredFraction1";
/// Field, double.
inline constexpr const char* UncoveredFraction2 = "UncoveredFraction2";
/// Field, double: the resolved value.
inline constexpr const char* Epsilon = "Epsilon";
/// Field, double: the resolved value.
inline constexpr const char* FlatCurvature = "FlatCurvature";
/// Field, double: the resolved value.
inline constexpr const char* MaximumLength = "MaximumLength";
/// Field, double.
inline constexpr const char* MedianSpacing = "MedianSpacing";
/// Field, string: surface / conformal (where stage 4 traced, stage 5 built).
inline constexpr const char* Domain = "Domain";
/// Field, double.
inline constexpr const char* MeanAngleDistortion = "MeanAngleDistortion";
/// Field, int.
inline constexpr const char* NumberOfSteps = "NumberOfSteps";
/// Field, int.
inline constexpr const char* NumberOfRejectedSteps = "NumberOfRejectedSteps";
/// Field, string: tensor / smooth.
inline constexpr const char* DirectionField = "DirectionField";
/// Field, double.
inline constexpr const char* FieldEnergy = "FieldEnergy";
/// Field, int.
inline constexpr const char* NumberOfFieldSingularities = "NumberOfFieldSingularities";
/// Field, double.
inline constexpr const char* FieldIndexSum = "FieldIndexSum";
/// Field, double.
inline constexpr const char* MinimumPairAngle = "MinimumPairAngle";
/// Field, double.
inline constexpr const char* MedianPairAngle = "MedianPairAngle";
/// Field, int.
inline constexpr const char* NumberOfDegeneratePairs = "NumberOfDegeneratePairs";
/// Point, 3 (output 1).
inline constexpr const char* LineDirection1 = "LineDirection1";
/// Point, 3 (output 1).
inline constexpr const char* LineDirection2 = "LineDirection2";
/// Point, double (output 1).
inline constexpr const char* LineFieldMagnitude = "LineFieldMagnitude";
/// Point, int (output 1).
inline constexpr const char* LineFieldValid = "LineFieldValid";
/// Point, 3: the surface's points when the output is the plane.
inline constexpr const char* SurfacePoints = "SurfacePoints";
/// Cell, double.
inline constexpr const char* AngleDistortion = "AngleDistortion";
/// Cell, double.
inline constexpr const char* AreaDistortion = "AreaDistortion";
/// Field, double.
inline constexpr const char* MaximumAngleDistortion = "MaximumAngleDistortion";
/// Field, double.
inline constexpr const char* MeanLogAreaDistortion = "MeanLogAreaDistortion";
/// Field, int.
inline constexpr const char* NumberOfFlippedFaces = "NumberOfFlippedFaces";
/// Field, double.
inline constexpr const char* ConformalEigenvalue = "ConformalEigenvalue";
/// Field, int.
inline constexpr const char* ConformalIterations = "ConformalIterations";

// Stage 5: the quad mesh (vtkPQQuadExtractor)
/// Point, int: QuadVertexKind.
inline constexpr const char* VertexKind = "VertexKind";
/// Point, 2 ints: the lines of family 1 and 2 through a vertex.
inline constexpr const char* LineIds = "LineIds";
/// Cell, double: diagonal distance / mean diagonal (also stage 6).
inline constexpr const char* Planarity = "Planarity";
/// Cell, double (also stage 6).
inline constexpr const char* AngleDefect = "AngleDefect";
/// Cell, double: the face's smallest corner angle, degrees (also stage 6).
inline constexpr const char* MinimumCornerAngle = "MinimumCornerAngle";
/// Field, double (also stage 6).
inline constexpr const char* QuadFraction = "QuadFraction";
/// Field, int per size.
inline constexpr const char* FaceSizeCounts = "FaceSizeCounts";
/// Field, int per valence.
inline constexpr const char* ValenceCounts = "ValenceCounts";
/// Field, double (also stage 6).
inline constexpr const char* MaxPlanarity = "MaxPlanarity";
/// Field, double (also stage 6).
inline constexpr const char* MeanPlanarity = "MeanPlanarity";
/// Field, double (also stage 6).
inline constexpr const char* MaxAbsAngleDefect = "MaxAbsAngleDefect";
/// Field, double, degrees: the smallest corner angle of any face (also stage 6).
inline constexpr const char* MinCornerAngle = "MinCornerAngle";
/// Field, double, degrees: the 1st percentile of all faces' corner angles (also stage 6).
inline constexpr const char* CornerAngleP1 = "CornerAngleP1";
/// Field, double: the largest longest-over-shortest edge of a face; +inf with an edge of
/// length 0 (also stage 6).
inline constexpr const char* MaxEdgeRatio = "MaxEdgeRatio";
/// Field, double: face area p95 / p5 (also stage 6).
inline constexpr const char* AreaSpread = "AreaSpread";
/// Field, int: interior vertices of valence other than 4 (also stage 6).
inline constexpr const char* NumberOfIrregularVertices = "NumberOfIrregularVertices";
/// Field, double.
inline constexpr const char* MinimumCrossingAngle = "MinimumCrossingAngle";
/// Field, double.
inline constexpr const char* MedianCrossingAngle = "MedianCrossingAngle";
/// Field, double.
inline constexpr const char* AreaRatio = "AreaRatio";
/// Field, int.
inline constexpr const char* SurfaceEulerCharacteristic = "SurfaceEulerCharacteristic";
/// Field, int.
inline constexpr const char* TopologyMatches = "TopologyMatches";
/// Field, int.
inline constexpr const char* NumberOfHoles = "NumberOfHoles";
/// Field, int.
inline constexpr const char* NumberOfTrimmedEnds = "NumberOfTrimmedEnds";
/// Field, int.
inline constexpr const char* NumberOfUmbilicsJoined = "NumberOfUmbilicsJoined";
/// Field, int.
inline constexpr const char* NumberOfUmbilicsDropped = "NumberOfUmbilicsDropped";
/// Field, int.
inline constexpr const char* NumberOfPolygonsSplit = "NumberOfPolygonsSplit";
/// Field, int.
inline constexpr const char* NumberOfTJunctionsJoined = "NumberOfTJunctionsJoined";
/// Field, int.
inline constexpr const char* NumberOfBoundaryEndsSnapped = "NumberOfBoundaryEndsSnapped";

// Stage 6: the PQ mesh (vtkPQPlanarizer)
/// Point, double.
inline constexpr const char* Displacement = "Displacement";
/// Point, double.
inline constexpr const char* Closeness = "Closeness";
/// Field, int.
inline constexpr const char* Converged = "Converged";
/// Field, int.
inline constexpr const char* Iterations = "Iterations";
/// Field, double.
inline constexpr const char* MeanCloseness = "MeanCloseness";
/// Field, double.
inline constexpr const char* MaxCloseness = "MaxCloseness";
/// Field, double.
inline constexpr const char* ReferenceDiagonal = "ReferenceDiagonal";
/// Field, int.
inline constexpr const char* NumberOfFixedVertices = "NumberOfFixedVertices";
/// Field, int: faces with every corner fixed that are not planar (nothing can change them).
inline constexpr const char* NumberOfFrozenFaces = "NumberOfFrozenFaces";
/// Field, double per iterate.
inline constexpr const char* HistoryMaxPlanarity = "HistoryMaxPlanarity";
/// Field, double per iterate.
inline constexpr const char* HistoryMeanPlanarity = "HistoryMeanPlanarity";
/// Field, double per iterate.
inline constexpr const char* HistoryMaxAngleDefect = "HistoryMaxAngleDefect";
/// Field, double per iterate.
inline constexpr const char* HistoryCloseness = "HistoryCloseness";
/// Field, double per iterate.
inline constexpr const char* HistoryFairness = "HistoryFairness";
/// Point, any: vertices to keep (input; the default of FixedArrayName).
inline constexpr const char* Fixed = "Fixed";

/// The arrays of one tensor field: stage 1's or stage 2's.
struct TensorArrayNames
{
  const char* Curvatures;
  const char* Direction1;
  const char* Direction2;
  const char* Valid;
};
inline constexpr TensorArrayNames PrincipalTensor{ PrincipalCurvatures, PrincipalDirection1,
  PrincipalDirection2, CurvatureValid };
inline constexpr TensorArrayNames RelativeTensor{ RelativeCurvatures, RelativeDirection1,
  RelativeDirection2, RelativeValid };

/// The string values of Domain, LineField and DirectionField.
inline constexpr const char* SurfaceDomain = "surface";
inline constexpr const char* ConformalDomain = "conformal";

} // namespace names
} // namespace pqmesh

#endif
