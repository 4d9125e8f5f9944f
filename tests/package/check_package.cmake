# Installs dropgrid into a scratch prefix, builds tests/package against it with find_package, and
# runs the result.  cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK=... -P check_package.cmake
file(REMOVE_RECURSE "${WORK}")
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK}/prefix")
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/package" -B "${WORK}/build" "-DCMAKE_PREFIX_PATH=${WORK}/prefix")
run(${CMAKE_COMMAND} --build "${WORK}/build")
run("${WORK}/build/c")
message(STATUS "${last_output}")

# The Python module, installed with the rest, imports with the system python3 and runs M37.
if(PYTHON AND PYTHON_DIR)
  run(${CMAKE_COMMAND} -E env "PYTHONPATH=${WORK}/prefix/${PYTHON_DIR}" PYTHONDONTWRITEBYTECODE=1 ${PYTHON}
      "${SOURCE_DIR}/tests/package/check_python.py" "${SOURCE_DIR}/examples/m37/m37.yaml" "${WORK}/prefix/${PYTHON_DIR}")
  message(STATUS "${last_output}")
endif()
