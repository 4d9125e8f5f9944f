# GoogleTest suite, one executable per area, each registered with ctest test by test.
find_package(GTest REQUIRED)
include(GoogleTest)

function(dropgrid_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dropgrid_io dropgrid_core GTest::gtest_main OpenMP::OpenMP_CXX)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DROPGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dropgrid_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

dropgrid_add_test(test_elements test_elements.cpp)
dropgrid_add_test(test_assembly test_assembly.cpp)
dropgrid_add_test(test_condensation test_condensation.cpp)
dropgrid_add_test(test_modes test_modes.cpp)
dropgrid_add_test(test_vector_kernels test_vector_kernels.cpp)

dropgrid_add_test(test_model_reader test_model_reader.cpp)

# Command-line behaviour: exit status, one-line errors, nothing written on failure.
function(dropgrid_cli_test name)
  cmake_parse_arguments(T "" "STATUS;OUTPUT;ABSENT;FILE;LINES" "ARGS" ${ARGN})
  set(defs -DEXPECT_STATUS=${T_STATUS} -DWORKDIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name})
  if(DEFINED T_OUTPUT)
    list(APPEND defs "-DEXPECT_OUTPUT=${T_OUTPUT}")
  endif()
  if(DEFINED T_ABSENT)
    list(APPEND defs -DEXPECT_ABSENT=${T_ABSENT})
  endif()
  if(DEFINED T_FILE)
    list(APPEND defs -DEXPECT_FILE=${T_FILE})
  endif()
  if(DEFINED T_LINES)
    list(APPEND defs -DEXPECT_LINES=${T_LINES})
  endif()
  string(REPLACE ";" "|" command "$<TARGET_FILE:dropgrid>;${T_ARGS}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_check.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR}/cli)
dropgrid_cli_test(unknown_key STATUS 1 LINES 1 ABSENT modes.json
  OUTPUT "bad_unknown_key.yaml:3:1: colour: unknown key 'colour'"
  ARGS modes ${cli_dir}/bad_unknown_key.yaml)
dropgrid_cli_test(missing_file STATUS 1 LINES 1 OUTPUT "no_such_model.yaml: cannot open"
  ARGS modes no_such_model.yaml)
dropgrid_cli_test(mechanism STATUS 1 LINES 1 ABSENT modes.json
  OUTPUT "mechanism\\.yaml: mechanism: the massless DOF rx of node [123] is not held"
  ARGS modes ${cli_dir}/mechanism.yaml)
dropgrid_cli_test(no_subcommand STATUS 106 ARGS)
dropgrid_cli_test(help STATUS 0 OUTPUT "modes" ARGS --help)

# The installed CMake package works from another project (not for sanitized builds, whose static
# libraries need the sanitizer runtime in the consumer too).
if(NOT DROPGRID_SANITIZE)
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package)
endif()
dropgrid_add_test(test_drop test_drop.cpp)
dropgrid_cli_test(solver_failure STATUS 1 FILE out/summary.json
  OUTPUT "solver failure at t = 0.010000 s: the run needs more than analysis.max_steps = 1000"
  ARGS run ${cli_dir}/solver_failure.yaml --out out)
