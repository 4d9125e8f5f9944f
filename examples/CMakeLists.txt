# Every example runs under ctest, as in its README.
add_test(NAME example.platform.modes
         COMMAND dropgrid modes ${CMAKE_CURRENT_SOURCE_DIR}/platform/platform.yaml -n 8
                 --out ${CMAKE_CURRENT_BINARY_DIR}/platform)
set_tests_properties(example.platform.modes PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "rigid-body modes: 3")
