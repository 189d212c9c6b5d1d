/**
 * @class   vtkPQConformalParameterization
 * @brief   spectral conformal parameterization of a disc-like surface (Documentation/fields.md)
 *
 * Input: a triangle surface of disc topology (one component, one boundary loop, no handles),
 * e.g. vtkPQMeshValidator's output. Mullen, Tong, Alliez and Desbrun 2008
 * (Filters/Core/Fields/ConformalParameterization.h, Documentation/fields.md): the map into the
 * plane that minimises the conformal energy with a free boundary, the eigenvector of the smallest
 * non-trivial eigenvalue, solved with Spectra and CHOLMOD. The map preserves orientation, is
 * centred and scaled to the surface's area.
 *
 * Output: the input with point data `ConformalCoordinates` (2 components: u, v) and cell data
 * `AngleDistortion` (σ1/σ2 of the map's Jacobian, 1 where conformal) and `AreaDistortion`
 * (area in the plane over area on the surface); field data `MeanAngleDistortion`,
 * `MaximumAngleDistortion`, `MeanLogAreaDistortion` (area-weighted means; |log| of the area
 * ratio), `NumberOfFlippedFaces`, `ConformalEigenvalue` and `ConformalIterations` (Spectra's
 * restarts). With OutputPlane on, the output's points are (u, v, 0): the parameter domain
 * itself, with the surface's points kept as point data `SurfacePoints`.
 *
 * A surface that is not a disc is an error (vtkPQErrorCode::BadInputError) naming what it is
 * instead (closed, so many boundary loops or components, its genus). Not threaded beyond CHOLMOD's
 * (single-threaded OpenBLAS here); the result is deterministic.
 */
#ifndef vtkPQConformalParameterization_h
#define vtkPQConformalParameterization_h

#include "Fields/DomainOptions.h" // For the defaults and ranges
#include "PQMeshFiltersModule.h"  // For export macro
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQConformalParameterization : public vtkPolyDataAlgorithm
{
public:
  static vtkPQConformalParameterization* New();
  vtkTypeMacro(vtkPQConformalParameterization, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Output the parameter domain (points (u, v, 0)) instead of the surface. Default: off.
  vtkSetMacro(OutputPlane, vtkTypeBool);
  vtkGetMacro(OutputPlane, vtkTypeBool);
  vtkBooleanMacro(OutputPlane, vtkTypeBool);
  ///@}

  ///@{
  /// Spectra's relative tolerance for the eigenpair. Default: 1e-10.
  vtkSetClampMacro(Tolerance, double, pqmesh::ConformalParameterizationOptions::ToleranceRange.Min,
    pqmesh::ConformalParameterizationOptions::ToleranceRange.Max);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /// Spectra's restarts at most. Default: 1000.
  vtkSetClampMacro(MaximumIterations, int,
    pqmesh::ConformalParameterizationOptions::MaximumIterationsRange.Min,
    pqmesh::ConformalParameterizationOptions::MaximumIterationsRange.Max);
  vtkGetMacro(MaximumIterations, int);
  ///@}

protected:
  vtkPQConformalParameterization() = default;
  ~vtkPQConformalParameterization() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkTypeBool OutputPlane = false;
  double Tolerance = pqmesh::ConformalParameterizationOptions().Tolerance;
  int MaximumIterations = pqmesh::ConformalParameterizationOptions().MaximumIterations;

private:
  vtkPQConformalParameterization(const vtkPQConformalParameterization&) = delete;
  void operator=(const vtkPQConformalParameterization&) = delete;
};

#endif
