add_subdirectory(pqmesh)
