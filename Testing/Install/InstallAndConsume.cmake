# cmake -DBUILD_DIR=... -DCONSUMER_DIR=... -DWORK_DIR=... -DGENERATOR=... -P InstallAndConsume.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function (run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (result)
    message(FATAL_ERROR "failed (${result}): ${ARGN}\n${out}\n${err}")
  endif ()
  set(output "${out}" PARENT_SCOPE)
endfunction ()

run("${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}")
run("${CMAKE_COMMAND}" -S "${CONSUMER_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
  "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_BUILD_TYPE=Release)
run("${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("${WORK_DIR}/build/consumer")
if (NOT output MATCHES "valid surface with [0-9]+ triangles, Euler characteristic 1")
  message(FATAL_ERROR "unexpected output of the consumer: ${output}")
endif ()
# The installed Python package imports too.
set(site "${prefix}/lib/python3/dist-packages")
if (NOT EXISTS "${site}/pqmesh/__init__.py")
  message(FATAL_ERROR "the Python package was not installed into ${site}")
endif ()
run("${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}" "${PYTHON}" -c
  "from pqmesh import vtkPQDefaultSurfaceSource as S; s = S(); s.SetEdgeLength(2.0); s.Update(); print(s.GetOutput().GetNumberOfPolys())")
message(STATUS "installed package works: ${output}")
