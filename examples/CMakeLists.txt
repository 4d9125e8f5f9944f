# Every example runs under ctest, as in its README.
add_test(NAME example.platform.modes
         COMMAND dropgrid modes ${CMAKE_CURRENT_SOURCE_DIR}/platform/platform.yaml -n 8
                 --out ${CMAKE_CURRENT_BINARY_DIR}/platform)
set_tests_properties(example.platform.modes PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "rigid-body modes: 3")

add_test(NAME example.platform.drop
         COMMAND dropgrid run ${CMAKE_CURRENT_SOURCE_DIR}/platform/platform.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/platform)
set_tests_properties(example.platform.drop PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "energy balance error [0-9.]+e-(0[7-9]|1[0-9])")

foreach(case m37 m37_with_m7)
  add_test(NAME example.m37.${case}
           COMMAND dropgrid run ${CMAKE_CURRENT_SOURCE_DIR}/m37/${case}.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/${case})
  set_tests_properties(example.m37.${case} PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "energy balance error [0-9.]+e-(0[7-9]|1[0-9])")
endforeach()

add_test(NAME example.truck
         COMMAND dropgrid run ${CMAKE_CURRENT_SOURCE_DIR}/truck/truck.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/truck)
set_tests_properties(example.truck PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "energy balance error [0-9.]+e-(0[7-9]|1[0-9])")

add_test(NAME example.airdrop_platform
         COMMAND dropgrid run ${CMAKE_CURRENT_SOURCE_DIR}/airdrop_platform/platform_truck.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/airdrop_platform)
set_tests_properties(example.airdrop_platform PROPERTIES LABELS example
  PASS_REGULAR_EXPRESSION "energy balance error [0-9.]+e-(0[7-9]|1[0-9])")
