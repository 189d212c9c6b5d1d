# Lines (stage 4): networks of curvature lines on the surface or in the conformal plane;
# LineNetwork.h is the stage's entry (directions, umbilics, tracing).
# LineTracer.h is the network tracer's internal state, shared by its parts (walk on the
# surface, walk in the plane, seeding).
pqmesh_core_folder(Lines
  DEPENDS Support Mesh Curvature Umbilics Fields
  HEADERS
    CurvatureLineTracing.h
    LineNetwork.h
    LineTracingOptions.h
    ParameterSpaceTracing.h
  SOURCES
    CurvatureLineTracing.cxx
    LineNetwork.cxx
    LineSeeding.cxx
    LineTracer.h
    LineWalk.cxx
    LineWalkInPlane.cxx
    ParameterSpaceTracing.cxx
)
