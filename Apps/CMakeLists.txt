add_subdirectory(pqmesh)
if (PQMESH_BUILD_STUDIO)
  add_subdirectory(studio)
endif ()
