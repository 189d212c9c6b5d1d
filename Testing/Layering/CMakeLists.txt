# The layering of the sources (Documentation/architecture.md): Core's folders include only the
# folders their pqmesh_core_folder() declares, Core includes no VTK, Filters nothing of
# Rendering or Apps, Rendering nothing of Apps, Apps only public Filters headers, and every
# vtkPQ*::RequestData fits on a screen (60 lines: fetch arrays, call one Core entry, store).
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter)
get_property(pqmesh_core_folders GLOBAL PROPERTY PQMESH_CORE_FOLDERS)
add_test(NAME layering
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py"
    "${PROJECT_SOURCE_DIR}" ${pqmesh_core_folders} --apps --max-request-data 60)
set_tests_properties(layering PROPERTIES LABELS layering)
