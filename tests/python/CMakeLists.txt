# The Python module's tests (pytest from Debian's python3-pytest), against the build tree's module.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(pytest_missing)
  message(FATAL_ERROR "the Python module's tests need pytest and numpy for ${Python_EXECUTABLE}: install python3-pytest "
                      "python3-numpy (scripts/setup.sh does), or configure with -DDROPGRID_PYTHON=OFF")
endif()
add_test(NAME python.pytest
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python DROPGRID_BINARY=$<TARGET_FILE:dropgrid>
                 DROPGRID_SOURCE_DIR=${PROJECT_SOURCE_DIR} PYTHONDONTWRITEBYTECODE=1
                 ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS python)

# The example script runs (without matplotlib it prints its table only).
add_test(NAME example.python_drop_height_study
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                 ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/drop_height_study.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/peak_g.png)
set_tests_properties(example.python_drop_height_study PROPERTIES LABELS "python;example"
                     PASS_REGULAR_EXPRESSION "peak deceleration")
