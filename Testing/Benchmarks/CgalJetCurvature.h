// CGAL's jet fitting (Monge_via_jet_fitting, Cazals & Pouget) as a CurvatureField in our
// convention, for the peer programs. See CurvaturePeerCGAL.cxx for the sign convention check.
#pragma once

#include "Curvature/CurvatureField.h"
#include "Mesh/TriangleMesh.h"

namespace pqmesh
{

/// CGAL's jet fit over the `rings`-ring of every vertex, fitting degree = Monge degree =
/// `degree`, converted to a CurvatureField in our convention. Vertices with fewer than
/// (d+1)(d+2)/2 neighbourhood points, or a non-finite result, are invalid.
CurvatureField CgalJetCurvature(const TriangleMesh& mesh, int rings, int degree);

} // namespace pqmesh
