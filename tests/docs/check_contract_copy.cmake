# docs/model-format.md is the repository's copy of the model contract, so that a fresh clone
# documents its own input. Where the workplace's shared folder is beside the repository, the
# copy must be identical to ../shared/spec/model-format.md; without it the test is skipped.
#   cmake -DSOURCE_DIR=... -P check_contract_copy.cmake
set(copy "${SOURCE_DIR}/docs/model-format.md")
set(shared "${SOURCE_DIR}/../shared/spec/model-format.md")
if(NOT EXISTS "${copy}")
  message(FATAL_ERROR "docs/model-format.md is missing")
endif()
if(NOT EXISTS "${shared}")
  message("no ../shared/spec/model-format.md beside the repository: nothing to compare")
  return()  # the test's SKIP_REGULAR_EXPRESSION turns this into a skip
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${copy}" "${shared}" RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "docs/model-format.md differs from ../shared/spec/model-format.md: copy the contract again "
                      "(cp ../shared/spec/model-format.md docs/) and implement what changed")
endif()
message("docs/model-format.md is the contract of ../shared/spec/")
