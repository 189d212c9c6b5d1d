/**
 * @class   vtkPQMeshValidator
 * @brief   checks that a polygonal mesh is a surface pqmesh can work on, and adds its normals
 *
 * The first filter of every pqmesh pipeline. Its output is a manifold, consistently oriented
 * triangle mesh (closed parts oriented outward) with the point array `Normals`, or nothing:
 *
 * - Polygons with more than three points and triangle strips are triangulated
 *   (vtkTriangleFilter), with a warning. Vertices and lines are dropped, with a warning. A
 *   polygon with fewer than three distinct points, or one that cannot be triangulated
 *   (self-intersecting), is a `degenerate-face` error: it is never dropped silently.
 * - The triangles are validated (pqmesh::TriangleMesh, see MeshValidation.h): empty mesh,
 *   NaN/Inf coordinates, point ids out of range, degenerate faces, duplicate faces, non-manifold
 *   edges and vertices, non-orientable or inconsistently oriented faces are errors; unreferenced
 *   points are a warning. On an error the filter reports it with vtkErrorMacro (the message
 *   names the defect and the elements, e.g. "non-manifold-edge: 1 edge is shared by more than
 *   two faces: edge 0-1"), sets vtkPQErrorCode::BadInputError and produces an empty output.
 * - With RepairOrientation on, an orientable mesh whose faces disagree is re-oriented (the
 *   majority of each component keeps its orientation) instead of rejected.
 *
 * Every issue found, errors and warnings, can be read back after Update() with
 * GetNumberOfIssues() and the GetIssue*() methods, also when the filter failed.
 *
 * Output: the input's points (as doubles, with their point data), the triangles, the point
 * array `Normals` (unit, angle-weighted by default), and field data describing the surface:
 * `NumberOfEdges` and `MeanEdgeLength` (of the input's polygons, not of their triangulation),
 * `NumberOfComponents`, `NumberOfBoundaryLoops`, `NumberOfBoundaryEdges`,
 * `EulerCharacteristic` (the same for the polygons and their triangulation), and per
 * component `ComponentGenus`, `ComponentBoundaryLoops`, `ComponentEulerCharacteristic`.
 */
#ifndef vtkPQMeshValidator_h
#define vtkPQMeshValidator_h

#include "Mesh/MeshOptions.h"    // For the defaults and ranges
#include "PQMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // For std::unique_ptr
#include <string> // For the issue accessors

class PQMESHFILTERS_EXPORT vtkPQMeshValidator : public vtkPolyDataAlgorithm
{
public:
  static vtkPQMeshValidator* New();
  vtkTypeMacro(vtkPQMeshValidator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Re-orient an orientable mesh whose faces disagree, instead of rejecting it. Default: off.
  vtkSetMacro(RepairOrientation, bool);
  vtkGetMacro(RepairOrientation, bool);
  vtkBooleanMacro(RepairOrientation, bool);
  ///@}

  ///@{
  /// Reverse closed components whose faces point inward. Default: on.
  vtkSetMacro(OrientClosedOutward, bool);
  vtkGetMacro(OrientClosedOutward, bool);
  vtkBooleanMacro(OrientClosedOutward, bool);
  ///@}

  enum NormalWeightings
  {
    /// Weight face normals by the face's angle at the vertex: independent of how the
    /// neighbourhood is triangulated (the default).
    ANGLE_WEIGHTED = 0,
    /// Weight face normals by area: biased towards large faces on irregular meshes.
    AREA_WEIGHTED = 1,
  };

  ///@{
  /// How vertex normals are computed. Default: ANGLE_WEIGHTED.
  vtkSetClampMacro(NormalWeighting, int, ANGLE_WEIGHTED, AREA_WEIGHTED);
  vtkGetMacro(NormalWeighting, int);
  void SetNormalWeightingToAngle() { this->SetNormalWeighting(ANGLE_WEIGHTED); }
  void SetNormalWeightingToArea() { this->SetNormalWeighting(AREA_WEIGHTED); }
  ///@}

  ///@{
  /// The issues the last update found, errors first as found, then warnings.
  int GetNumberOfIssues() const;
  /// A stable name such as "non-manifold-edge" or "polygons-triangulated".
  std::string GetIssueName(int i) const;
  /// True for an error (the mesh was rejected), false for a warning.
  bool GetIssueIsError(int i) const;
  /// How many elements have the defect.
  vtkIdType GetIssueCount(int i) const;
  /// A sentence naming the defect and the first elements that have it.
  std::string GetIssueMessage(int i) const;
  /// Changes made to the faces (orientation repaired, closed parts reversed).
  int GetNumberOfRepairs() const;
  std::string GetRepair(int i) const;
  /// Whether the last update found an error.
  bool HasErrors() const;
  ///@}

protected:
  vtkPQMeshValidator();
  ~vtkPQMeshValidator() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool RepairOrientation = pqmesh::MeshOptions().RepairOrientation;
  bool OrientClosedOutward = pqmesh::MeshOptions().OrientClosedOutward;
  int NormalWeighting = ANGLE_WEIGHTED;

public:
  /// What validation found (defined in the .cxx; read it through the GetIssue*() methods).
  struct Issues;

private:
  vtkPQMeshValidator(const vtkPQMeshValidator&) = delete;
  void operator=(const vtkPQMeshValidator&) = delete;

  std::unique_ptr<Issues> Found;
};

#endif
