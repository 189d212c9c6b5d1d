/**
 * @class   vtkPQDefaultSurfaceSource
 * @brief   the embedded default surface of `pqmesh run`: a freeform roof
 *
 * A smooth open height field over a rounded, irregular outline about 32 m x 23 m, with a round
 * hill whose top is nearly umbilic, an elongated hill, the saddle between them, a dip near the
 * front edge and a sag towards the curved boundary (see Data/DefaultSurface.h for the formula).
 * Irregularly triangulated (valences 4 to 8, Delaunay), about 35,000 triangles at the default
 * EdgeLength; the same points and faces on every machine for the same EdgeLength and Seed.
 * Faces point up (+z). The output has no arrays: pass it through vtkPQMeshValidator for normals.
 */
#ifndef vtkPQDefaultSurfaceSource_h
#define vtkPQDefaultSurfaceSource_h

#include "PQMeshFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class PQMESHFILTERS_EXPORT vtkPQDefaultSurfaceSource : public vtkPolyDataAlgorithm
{
public:
  static vtkPQDefaultSurfaceSource* New();
  vtkTypeMacro(vtkPQDefaultSurfaceSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Target edge length in model units (metres). Default: 0.2 (about 35,000 triangles).
  /// Clamped to [0.02, 10].
  vtkSetClampMacro(EdgeLength, double, 0.02, 10.0);
  vtkGetMacro(EdgeLength, double);
  ///@}

  ///@{
  /// Seed of the triangulation's jitter. Default: 20261214.
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

protected:
  vtkPQDefaultSurfaceSource();
  ~vtkPQDefaultSurfaceSource() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double EdgeLength = 0.2;
  unsigned int Seed = 20261214;

private:
  vtkPQDefaultSurfaceSource(const vtkPQDefaultSurfaceSource&) = delete;
  void operator=(const vtkPQDefaultSurfaceSource&) = delete;
};

#endif
