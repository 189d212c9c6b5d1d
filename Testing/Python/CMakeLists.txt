# The Python wrapping: /usr/bin/python3 imports our classes and runs them in pipelines with
# Debian's vtkmodules.
add_test(NAME python-pipeline
  COMMAND "${Python3_EXECUTABLE}" -m unittest -v test_pipeline
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python-pipeline PROPERTIES
  LABELS python
  ENVIRONMENT "PYTHONPATH=${PQMESH_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")

# The examples of Documentation/examples, run as a user runs them (they render: the suite runs
# under xvfb-run); --check reads the PNG back and fails on a wrong size or a blank picture.
set(examples "${PROJECT_SOURCE_DIR}/Documentation/examples")
if (PQMESH_HAVE_SHARED)
  add_test(NAME example-pipeline-to-png
    COMMAND "${Python3_EXECUTABLE}" "${examples}/pipeline_to_png.py"
      "${PQMESH_SHARED_DIR}/data/inspired_mesh.obj"
      -o "${CMAKE_CURRENT_BINARY_DIR}/example-pipeline-to-png.png" --check)
  set_tests_properties(example-pipeline-to-png PROPERTIES
    LABELS python
    ENVIRONMENT "PYTHONPATH=${PQMESH_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
else ()
  pqmesh_add_skipped_test(example-pipeline-to-png python)
endif ()
add_test(NAME example-design-loop
  COMMAND "${Python3_EXECUTABLE}" "${examples}/design_loop.py" --lines
    -o "${CMAKE_CURRENT_BINARY_DIR}/example-design-loop.png" --check)
set_tests_properties(example-design-loop PROPERTIES
  LABELS python
  ENVIRONMENT "PYTHONPATH=${PQMESH_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
