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

dropgrid_add_test(test_model_reader test_model_reader.cpp)
