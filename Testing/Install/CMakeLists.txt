# Installs the build into a scratch prefix and builds a separate project against it with
# find_package(PQMesh): the installed package must work for users.
add_test(NAME install-find-package
  COMMAND "${CMAKE_COMMAND}"
    "-DBUILD_DIR=${PROJECT_BINARY_DIR}"
    "-DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
    "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work"
    "-DGENERATOR=${CMAKE_GENERATOR}"
    "-DPYTHON=${Python3_EXECUTABLE}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/InstallAndConsume.cmake")
set_tests_properties(install-find-package PROPERTIES LABELS install TIMEOUT 600 RUN_SERIAL ON)
