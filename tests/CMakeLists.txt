# GoogleTest suite, one executable per area, each registered with ctest test by test.
find_package(GTest REQUIRED)
include(GoogleTest)

function(dropgrid_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE dropgrid_io dropgrid_generators GTest::gtest_main OpenMP::OpenMP_CXX)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DROPGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  dropgrid_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

dropgrid_add_test(test_elements test_elements.cpp)
dropgrid_add_test(test_frames test_frames.cpp)
dropgrid_add_test(test_attitude test_attitude.cpp)
dropgrid_add_test(test_design test_design.cpp)
dropgrid_add_test(test_deck1970 test_deck1970.cpp)
dropgrid_add_test(test_calculix_writer test_calculix_writer.cpp)
dropgrid_add_test(test_sweep_plan test_sweep_plan.cpp)
dropgrid_add_test(test_assembly test_assembly.cpp)
dropgrid_add_test(test_condensation test_condensation.cpp)
dropgrid_add_test(test_block_cholesky test_block_cholesky.cpp)
dropgrid_add_test(test_supernodal_solve test_supernodal_solve.cpp)
dropgrid_add_test(test_modes test_modes.cpp)
dropgrid_add_test(test_vector_kernels test_vector_kernels.cpp)
dropgrid_add_test(test_time_integrator test_time_integrator.cpp)
target_link_libraries(test_vector_kernels PRIVATE dropgrid_sundials)  # tests an internal header

dropgrid_add_test(test_model_reader test_model_reader.cpp)
dropgrid_add_test(test_validate test_validate.cpp)
dropgrid_add_test(test_results_io test_results_io.cpp)
dropgrid_add_test(test_generators test_generators.cpp)

# Command-line behaviour: exit status, one-line errors, nothing written on failure.
function(dropgrid_cli_test name)
  cmake_parse_arguments(T "STDOUT_EMPTY" "STATUS;OUTPUT;ABSENT;FILE;LINES" "ARGS" ${ARGN})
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
  if(T_STDOUT_EMPTY)
    list(APPEND defs -DEXPECT_STDOUT_EMPTY=ON)
  endif()
  string(REPLACE ";" "|" command "$<TARGET_FILE:dropgrid>;${T_ARGS}")
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${command}" ${defs}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_and_check.cmake)
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

set(cli_dir ${CMAKE_CURRENT_SOURCE_DIR}/cli)
dropgrid_cli_test(unknown_key STATUS 2 LINES 1 ABSENT modes.json
  OUTPUT "bad_unknown_key.yaml:3:1: colour: unknown key 'colour'"
  ARGS modes ${cli_dir}/bad_unknown_key.yaml)
dropgrid_cli_test(missing_file STATUS 2 LINES 1 OUTPUT "no_such_model.yaml: cannot open"
  ARGS modes no_such_model.yaml)
dropgrid_cli_test(mechanism STATUS 2 LINES 1 ABSENT modes.json
  OUTPUT "mechanism\\.yaml:8:[0-9]+: nodes\\.[123]: mechanism: the massless DOF rx of node [123] is not held"
  ARGS modes ${cli_dir}/mechanism.yaml)
# The 1970 program's decks: the M37 deck imports; a card that does not parse is named, nothing written.
dropgrid_cli_test(import_deck STATUS 0 FILE m37.yaml OUTPUT "wrote m37.yaml: 9 nodes, 6 members, 2 springs, 6 masses, 5 pads"
  ARGS import deck1970 ${PROJECT_SOURCE_DIR}/examples/m37/m37_1970.deck -o m37.yaml)
dropgrid_cli_test(import_bad_deck STATUS 2 LINES 1 ABSENT m37.yaml
  OUTPUT "bad_columns\\.deck: card 4: columns 21-40: '              0\\.3x93' is not a number \\(F20\\.4\\)"
  ARGS import deck1970 ${cli_dir}/bad_columns.deck -o m37.yaml)
# Command-line mistakes: one "dropgrid: error:" line that says what is allowed, exit status 2.
dropgrid_cli_test(no_subcommand STATUS 2 LINES 1
  OUTPUT "^dropgrid: error: no command given. the commands are: modes, run, design, import, export, plot, report, show, sweep, generate, help" ARGS)
dropgrid_cli_test(unknown_subcommand STATUS 2 LINES 1
  OUTPUT "^dropgrid: error: unknown command 'rnu' \\(did you mean 'run'\\?\\). the commands are: modes, run,"
  ARGS rnu model.yaml)
dropgrid_cli_test(unknown_generator STATUS 2 LINES 1
  OUTPUT "unknown command 'gird' of dropgrid generate \\(did you mean 'grid'\\?\\). the commands are: grid, ladder, platform"
  ARGS generate gird -o x.yaml)
dropgrid_cli_test(option_not_positive STATUS 2 LINES 1
  OUTPUT "^dropgrid: error: modes: --count: must be above 0, not 0 \\(see dropgrid help modes\\)\n$"
  ARGS modes ${cli_dir}/mechanism.yaml -n 0)
dropgrid_cli_test(option_not_a_number STATUS 2 LINES 1
  OUTPUT "generate grid: --spacing: must be a number above 0, not 'wide'"
  ARGS generate grid --nx 3 --ny 3 --spacing wide -o x.yaml)
dropgrid_cli_test(unknown_option STATUS 2 LINES 1 ABSENT out
  OUTPUT "^dropgrid: error: run: unknown option or extra argument '--bogus' \\(see dropgrid help run\\)"
  ARGS run ${cli_dir}/mechanism.yaml --out out --bogus)
# A valid model with a link that is seldom meant: the run or modes goes on, with a warning at its line.
dropgrid_cli_test(spring_apart_in_plan STATUS 0 FILE modes.json
  OUTPUT "dropgrid: warning: [^\n]*spring_apart\\.yaml:15:5: springs\\[0\\]: the spring joins nodes 1 and 3, 5 in apart in plan: a rigid rotation"
  ARGS modes ${cli_dir}/spring_apart.yaml --out .)
dropgrid_cli_test(set_beyond_a_list STATUS 2 LINES 1 ABSENT out/summary.json
  OUTPUT "mechanism\\.yaml: --set members\\[5\\]\\.section=bar: members\\[5\\]\\.section: members has 2 items, no \\[5\\]"
  ARGS run ${cli_dir}/mechanism.yaml --out out --set members[5].section=bar)
dropgrid_cli_test(help_command STATUS 0 OUTPUT "generate" ARGS help)
dropgrid_cli_test(help_of_a_command STATUS 0 OUTPUT "Usage: dropgrid generate grid .*--nx" ARGS help generate grid)
dropgrid_cli_test(help_of_no_command STATUS 2 LINES 1 OUTPUT "unknown command 'rnu' \\(did you mean 'run'" ARGS help rnu)
dropgrid_cli_test(help STATUS 0 OUTPUT "modes" ARGS --help)
dropgrid_cli_test(folder_as_model STATUS 2 LINES 1 OUTPUT "cli: is a folder, not a model file" ARGS modes ${cli_dir})
dropgrid_cli_test(rk4_unstable STATUS 2 LINES 1 ABSENT out/summary.json
  OUTPUT "rk4_unstable\\.yaml:[0-9]+:[0-9]+: analysis\\.h: rk4 with h = 0\\.001 s is unstable on this model: its highest natural frequency is 139[0-9] Hz"
  ARGS run ${cli_dir}/rk4_unstable.yaml --out out)
dropgrid_cli_test(integrator_auto STATUS 0
  OUTPUT "integrator exact, 20 ms[^\n]*\n  integrator auto chose exact: 2 massed DOFs, at most 200"
  ARGS run ${cli_dir}/no_integrator.yaml --out out)

# The installed CMake package works from another project (not for sanitized builds, whose static
# libraries need the sanitizer runtime in the consumer too).
if(NOT DROPGRID_SANITIZE)
add_test(NAME package.find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/package "-DPYTHON=$<$<BOOL:${DROPGRID_HAVE_PYTHON}>:${Python_EXECUTABLE}>"
                 "-DPYTHON_DIR=$<$<BOOL:${DROPGRID_HAVE_PYTHON}>:${DROPGRID_PYTHON_INSTALL_DIR}>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/package/check_package.cmake)
set_tests_properties(package.find_package PROPERTIES LABELS package)
endif()
dropgrid_add_test(test_drop test_drop.cpp)
dropgrid_add_test(test_m37_exact test_m37_exact.cpp)
dropgrid_add_test(test_cushion_cases test_cushion_cases.cpp)
dropgrid_add_test(test_cushion_pad test_cushion_pad.cpp)
dropgrid_add_test(test_exact_integrator test_exact_integrator.cpp)
dropgrid_add_test(test_properties test_properties.cpp)
dropgrid_add_test(test_newton_solvers test_newton_solvers.cpp)
dropgrid_add_test(test_run_limits test_run_limits.cpp)
dropgrid_add_test(test_integrator_choice test_integrator_choice.cpp)
dropgrid_add_test(test_threads test_threads.cpp)
add_subdirectory(fuzz)
if(DROPGRID_HAVE_PYTHON)
  add_subdirectory(python)
endif()
dropgrid_add_test(test_sha256 test_sha256.cpp)
dropgrid_add_test(test_cfc_filter test_cfc_filter.cpp)
dropgrid_add_test(test_process_start test_process_start.cpp)
target_link_libraries(test_process_start PRIVATE dropgrid_process)
dropgrid_add_test(test_result_folder test_result_folder.cpp)  # runs the program itself
target_compile_definitions(test_result_folder PRIVATE DROPGRID_BINARY="$<TARGET_FILE:dropgrid>")
add_dependencies(test_result_folder dropgrid)
dropgrid_cli_test(stiff_model_says_so_early STATUS 3 FILE out/summary.json
  OUTPUT "at this rate it needs about [0-9.e+]+ steps, more than analysis.max_steps = 1000000.*raise analysis.max_steps"
  ARGS run ${cli_dir}/stiff_m37.yaml --out out)
dropgrid_cli_test(solver_failure STATUS 3 FILE out/summary.json
  OUTPUT "run incomplete at t = 0.010000 s: the run needs more than analysis.max_steps = 1000"
  ARGS run ${cli_dir}/solver_failure.yaml --out out)

# --- Result files read back: ParaView series, plots, report (issue 5) -------------------------
# They need gnuplot, Chromium and a Python with VTK and numpy (Debian's python3-vtk9, installed
# for Debian's own interpreter, which a Python on PATH, e.g. a pyenv one, may hide).
find_program(DROPGRID_GNUPLOT gnuplot)
find_program(DROPGRID_CHROMIUM NAMES chromium chromium-browser)
find_program(DROPGRID_PYTHON_ON_PATH python3)
set(DROPGRID_VTK_PYTHON "")
foreach(py IN ITEMS "${DROPGRID_PYTHON_ON_PATH}" /usr/bin/python3)  # the second: Debian's interpreter
  if(py AND NOT DROPGRID_VTK_PYTHON)
    execute_process(COMMAND ${py} -c "import vtk, numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(DROPGRID_VTK_PYTHON ${py})
    endif()
  endif()
endforeach()
if(NOT DROPGRID_GNUPLOT OR NOT DROPGRID_CHROMIUM OR NOT DROPGRID_VTK_PYTHON)
  message(FATAL_ERROR "the result-file tests need gnuplot, chromium and python3 with VTK: install gnuplot-nox "
                      "chromium python3-vtk9 python3-numpy (scripts/setup.sh does), or configure with "
                      "-DDROPGRID_BUILD_TESTS=OFF")
endif()

set(results_dir ${CMAKE_CURRENT_BINARY_DIR}/results)
set(results_src ${CMAKE_CURRENT_SOURCE_DIR}/results)
foreach(model m37 m37_with_m7)
  add_test(NAME results.run_${model}
           COMMAND dropgrid run ${PROJECT_SOURCE_DIR}/examples/m37/${model}.yaml --out ${results_dir}/${model} -q)
  set_tests_properties(results.run_${model} PROPERTIES FIXTURES_SETUP run_${model} LABELS results)
endforeach()
add_test(NAME results.vtk_series
         COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_vtk_series.py $<TARGET_FILE:dropgrid>
                 ${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml ${results_dir}/vtk)
add_test(NAME results.plots
         COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_plots.py $<TARGET_FILE:dropgrid>
                 ${results_dir}/m37 ${results_dir}/m37_with_m7 ${results_dir}/plots)
add_test(NAME results.report
         COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_report.py $<TARGET_FILE:dropgrid> ${DROPGRID_CHROMIUM}
                 ${results_dir}/m37 ${results_dir}/report ${PROJECT_BINARY_DIR}/artifacts/report.png)
add_test(NAME results.metadata
         COMMAND ${CMAKE_COMMAND} -DDROPGRID=$<TARGET_FILE:dropgrid> -DMODEL=${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml
                 -DOUT=${results_dir}/metadata -P ${results_src}/check_metadata.cmake)
add_test(NAME results.integrator_choice
         COMMAND ${CMAKE_COMMAND} -DDROPGRID=$<TARGET_FILE:dropgrid> -DMODEL=${CMAKE_CURRENT_SOURCE_DIR}/cli/no_integrator.yaml
                 -DOUT=${results_dir}/integrator_choice -P ${results_src}/check_integrator_choice.cmake)
set_tests_properties(results.integrator_choice PROPERTIES LABELS results)
add_test(NAME results.run_m37_members
         COMMAND dropgrid run ${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml --out ${results_dir}/m37_members -q
                 "--set=output.members=[[1, 7], [7, 3]]")
set_tests_properties(results.run_m37_members PROPERTIES FIXTURES_SETUP run_m37_members LABELS results)
add_test(NAME results.members COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_members.py ${results_dir}/m37_members)
set_tests_properties(results.members PROPERTIES FIXTURES_REQUIRED run_m37_members LABELS results)
add_test(NAME results.frames
         COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_frames.py $<TARGET_FILE:dropgrid>
                 ${PROJECT_SOURCE_DIR}/examples/truck/truck.yaml ${results_dir}/frames)
set_tests_properties(results.frames PROPERTIES LABELS results)
# With MPI built in, the same sweep on two ranks (mpirun -np 2) must equal the one-process one.
set(sweep_mpirun "")
if(DROPGRID_SWEEP_MPI AND DROPGRID_MPIRUN)
  set(sweep_mpirun ${DROPGRID_MPIRUN})
endif()
add_test(NAME sweep.m37
         COMMAND ${DROPGRID_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sweep/check_sweep.py $<TARGET_FILE:dropgrid>
                 ${CMAKE_CURRENT_SOURCE_DIR}/sweep/m37_sweep.yaml ${CMAKE_CURRENT_BINARY_DIR}/sweep ${sweep_mpirun})
set_tests_properties(sweep.m37 PROPERTIES LABELS results)
add_test(NAME design.cli
         COMMAND ${DROPGRID_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/design/check_design.py $<TARGET_FILE:dropgrid> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/design)
set_tests_properties(design.cli PROPERTIES LABELS results)
# CalculiX cross-check of `dropgrid export inp`: skipped, with the reason, where ccx is missing
# (scripts/setup.sh installs Debian's calculix-ccx).
find_program(DROPGRID_CCX ccx)
if(DROPGRID_CCX)
  add_test(NAME calculix.frequencies
           COMMAND ${DROPGRID_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/calculix/check_calculix.py $<TARGET_FILE:dropgrid> ${DROPGRID_CCX}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calculix)
  add_test(NAME calculix.drop
           COMMAND ${DROPGRID_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/calculix/check_calculix_drop.py $<TARGET_FILE:dropgrid> ${DROPGRID_CCX}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calculix_drop)
else()
  foreach(name calculix.frequencies calculix.drop)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo "ccx (Debian's calculix-ccx) not found: the CalculiX cross-check is skipped")
    set_tests_properties(${name} PROPERTIES SKIP_REGULAR_EXPRESSION "is skipped")
  endforeach()
endif()
set_tests_properties(calculix.frequencies calculix.drop PROPERTIES LABELS results)
add_test(NAME results.run_m37_rotations
         COMMAND dropgrid run ${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml --out ${results_dir}/m37_rotations -q
                 --set output.rotations=true)
set_tests_properties(results.run_m37_rotations PROPERTIES FIXTURES_SETUP run_m37_rotations LABELS results)
add_test(NAME results.rotations COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_rotations.py ${results_dir}/m37_rotations)
set_tests_properties(results.rotations PROPERTIES FIXTURES_REQUIRED run_m37_rotations LABELS results)
add_test(NAME results.history_units
         COMMAND ${DROPGRID_VTK_PYTHON} ${results_src}/check_history_units.py ${results_dir}/m37)
set_tests_properties(results.history_units PROPERTIES FIXTURES_REQUIRED run_m37)
set_tests_properties(results.vtk_series results.plots results.report results.metadata results.history_units PROPERTIES LABELS results)
set_tests_properties(results.plots PROPERTIES FIXTURES_REQUIRED "run_m37;run_m37_with_m7")
set_tests_properties(results.report PROPERTIES FIXTURES_REQUIRED run_m37)

# Bad input to plot and report: one line, non-zero exit, nothing written.
dropgrid_cli_test(plot_no_history STATUS 2 LINES 1 ABSENT plot_a.png
  OUTPUT "history\\.csv: no such file" ARGS plot .)
dropgrid_cli_test(plot_unknown_node STATUS 2 LINES 1 ABSENT out.png
  OUTPUT "m37/history\\.csv: node 99 is not in the history \\(output nodes: 1, 5, 2, 6, 13, 14\\)"
  ARGS plot ${results_dir}/m37 --nodes 1,99 -o out.png)
dropgrid_cli_test(plot_unknown_pad STATUS 2 LINES 1 ABSENT out.png
  OUTPUT "m37/history\\.csv: no pad on node 2 \\(pads: 1, 3, 4, 13, 14\\)"
  ARGS plot ${results_dir}/m37 --quantity crush --nodes 2 -o out.png)
dropgrid_cli_test(plot_unknown_quantity STATUS 2 LINES 1 ABSENT out.png
  OUTPUT "--quantity: unknown quantity 'jerk' \\(expected w, v, a, force, crush, energy, force-crush, moment or torque\\)"
  ARGS plot ${results_dir}/m37 --quantity jerk -o out.png)
dropgrid_cli_test(plot_bad_format STATUS 2 LINES 1 ABSENT out.pdf
  OUTPUT "out\\.pdf: unknown picture format '\\.pdf' \\(use \\.png or \\.svg\\)"
  ARGS plot ${results_dir}/m37 -o out.pdf)
dropgrid_cli_test(report_no_history STATUS 2 LINES 1 ABSENT report.html
  OUTPUT "history\\.csv: no such file" ARGS report . -o report.html)
# A picture that cannot be written is one line, and nothing on stdout (gnuplot that cannot open
# its file writes the PNG there, onto a terminal); folders above the picture are made.
dropgrid_cli_test(plot_cannot_write STATUS 1 LINES 1 STDOUT_EMPTY
  OUTPUT "^dropgrid: error: /proc/dropgrid\\.png: cannot write the picture"
  ARGS plot ${results_dir}/m37 -o /proc/dropgrid.png)
dropgrid_cli_test(plot_makes_its_folder STATUS 0 FILE pictures/m37/a.png
  ARGS plot ${results_dir}/m37 -o pictures/m37/a.png)
dropgrid_cli_test(report_not_html STATUS 2 LINES 1 ABSENT report.pdf
  OUTPUT "-o report\\.pdf: the report is an HTML page; give a file name ending in \\.html"
  ARGS report ${results_dir}/m37 -o report.pdf)
set_tests_properties(cli.plot_unknown_node cli.plot_unknown_pad cli.plot_unknown_quantity cli.plot_bad_format
                     cli.plot_cannot_write cli.plot_makes_its_folder cli.report_not_html
                     PROPERTIES FIXTURES_REQUIRED run_m37)

# dropgrid generate: a generated file runs; bad options are one-line errors.
dropgrid_cli_test(generate_grid STATUS 0 FILE grid.yaml OUTPUT "wrote grid\\.yaml: 80 nodes, 142 members, 6 pads"
  ARGS generate grid --nx 10 --ny 8 -o grid.yaml)
# dropgrid show: the echo of the model and its plan view.
dropgrid_cli_test(show_plan STATUS 0 FILE plans/m37.svg
  OUTPUT "total weight 71\\.2 lbf.*crush forces 854 lbf in all.*wrote plans/m37\\.svg"
  ARGS show ${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml -o plans/m37.svg)
dropgrid_cli_test(generate_makes_its_folder STATUS 0 FILE models/grid.yaml
  ARGS generate grid --nx 3 --ny 3 -o models/grid.yaml)
dropgrid_cli_test(generate_ladder_station STATUS 2 LINES 1 ABSENT truck.yaml
  OUTPUT "generate ladder: every station must lie on the rails"
  ARGS generate ladder --rear-axle 400 -o truck.yaml)
dropgrid_cli_test(generate_ladder_law STATUS 2 LINES 1 ABSENT truck.yaml
  OUTPUT "--law elastic_plastic needs honeycomb pads"
  ARGS generate ladder --law elastic_plastic -o truck.yaml)

# The contract in the repository is the workplace's contract (skipped where ../shared is absent).
add_test(NAME docs.contract_copy COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_contract_copy.cmake)
set_tests_properties(docs.contract_copy PROPERTIES LABELS docs SKIP_REGULAR_EXPRESSION "nothing to compare")
