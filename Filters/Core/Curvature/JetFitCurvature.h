// Curvature by local polynomial (jet) fitting: the height of the neighbours over the vertex's
// tangent plane is fitted by a polynomial in least squares, and the shape operator of the fitted
// surface is taken at the vertex (Cazals & Pouget 2005, as CGAL's Monge_via_jet_fitting and
// libigl's principal_curvature do).
#pragma once

#include "Curvature/CurvatureField.h"
#include "Curvature/CurvatureOptions.h"
#include "Support/Progress.h"

namespace pqmesh
{

/// Fits every referenced vertex of `mesh`. Normals: the fitted surface's, oriented like
/// `vertexNormals` (used as the fit's first frame). Diagnostic: the condition number of the
/// fit (the ratio of the largest to the smallest diagonal entry of the pivoted QR factor of the
/// scaled design matrix). Unreferenced vertices and vertices with fewer than 8 neighbours in
/// their rings (even after widening them to 4 rings) are invalid.
///
/// Boundary vertices are fitted from their one-sided neighbourhood, which extrapolates: still
/// valid, less accurate (see Documentation/curvature.md for the measured errors).
CurvatureField EstimateCurvatureByJetFit(
  const TriangleMesh& mesh, const Points& vertexNormals, const JetFitOptions& options = {});

/// Sets vertex v of `field` from the derivatives at (0, 0) of a height function h(u, v) over the
/// frame (t1, t2, normal): h_u, h_v, h_uu, h_uv, h_vv. The surface's normal there is the graph's
/// (tilted by the gradient); the shape operator is that of the graph with upward normal.
void SetFromGraphDerivatives(CurvatureField& field, Index v, const Eigen::Vector3d& t1,
  const Eigen::Vector3d& t2, const Eigen::Vector3d& normal, double hu, double hv, double huu,
  double huv, double hvv);

/// Reusable buffers of FitJetAtVertex (one per thread).
struct JetFitScratch
{
  Eigen::MatrixXd Design;
  Eigen::VectorXd Heights;
};

/// Fits a jet of `degree` (2 or 3) to the points `neighbors` (vertex v among them) over the
/// plane of `normal` at v and sets vertex v of `field` (Diagnostic: the condition number).
/// Returns false, leaving the field untouched, when there are too few points or the fit's
/// condition number exceeds `maxCondition`.
bool FitJetAtVertex(const TriangleMesh& mesh, Index v, const Eigen::Vector3d& normal,
  const std::vector<Index>& neighbors, int degree, double maxCondition, JetFitScratch& scratch,
  CurvatureField& field);

} // namespace pqmesh
