# The Python wrapping: /usr/bin/python3 imports our classes and runs them in pipelines with
# Debian's vtkmodules.
add_test(NAME python-pipeline
  COMMAND "${Python3_EXECUTABLE}" -m unittest -v test_pipeline
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(python-pipeline PROPERTIES
  LABELS python
  ENVIRONMENT "PYTHONPATH=${PQMESH_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
