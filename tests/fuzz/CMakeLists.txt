# The model reader's fuzz target (issue 11), built two ways:
#   fuzz_replay        any compiler: runs the target over files and folders; ctest replays the
#                      corpus, every input the fuzzer found and the examples with it
#   fuzz_model_reader  libFuzzer (clang, DROPGRID_FUZZ=ON): scripts/fuzz.sh MINUTES runs it
add_executable(fuzz_replay model_reader_target.cpp replay_main.cpp)
target_include_directories(fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_replay PRIVATE dropgrid_io)
dropgrid_target_defaults(fuzz_replay)
if(DROPGRID_BUILD_TESTS)
  add_test(NAME fuzz.replay
           COMMAND fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/found
                   ${PROJECT_SOURCE_DIR}/tests/cli ${PROJECT_SOURCE_DIR}/examples/m37 ${PROJECT_SOURCE_DIR}/examples/platform
                   ${PROJECT_SOURCE_DIR}/examples/truck ${PROJECT_SOURCE_DIR}/examples/airdrop_platform)
  set_tests_properties(fuzz.replay PROPERTIES LABELS unit)
endif()

if(DROPGRID_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DROPGRID_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang (scripts/fuzz.sh does)")
  endif()
  add_executable(fuzz_model_reader model_reader_target.cpp)
  target_include_directories(fuzz_model_reader PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_model_reader PRIVATE dropgrid_io)
  target_link_options(fuzz_model_reader PRIVATE -fsanitize=fuzzer)
  dropgrid_target_defaults(fuzz_model_reader)
endif()
