# Planarization (stage 6): planar quad perturbation (thesis 4.3). The constraints and corner
# guards in closed form, the reference projector, the problem set-up, and the planarizer
# (Planarizer.h, internal) with its energy and its solvers.
pqmesh_core_folder(Planarization
  DEPENDS Support Mesh
  HEADERS
    Planarization.h
    PlanarizationOptions.h
  SOURCES
    PlanarityConstraints.cxx
    PlanarityConstraints.h
    Planarization.cxx
    PlanarizationProblem.cxx
    PlanarizationProblem.h
    Planarizer.h
    PlanarizerEnergy.cxx
    PlanarizerSolver.cxx
    ReferenceProjector.cxx
    ReferenceProjector.h
    SymmetricSystem.cxx
    SymmetricSystem.h
)
