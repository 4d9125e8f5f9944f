# Google Benchmark programs (DROPGRID_BUILD_BENCHMARKS). Run from the build folder, e.g.
#   ./benchmarks/bench_foundation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
find_package(benchmark REQUIRED)
add_executable(bench_foundation bench_foundation.cpp peak_memory.cpp benchmark_main.cpp)
target_include_directories(bench_foundation PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_foundation PRIVATE dropgrid_generators dropgrid_process benchmark::benchmark OpenMP::OpenMP_CXX)
dropgrid_target_defaults(bench_foundation)

add_executable(bench_drop bench_drop.cpp benchmark_main.cpp)
target_include_directories(bench_drop PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_drop PRIVATE DROPGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_drop PRIVATE dropgrid_io dropgrid_generators dropgrid_process benchmark::benchmark OpenMP::OpenMP_CXX)
dropgrid_target_defaults(bench_drop)

# Scaling from 10 x 10 to 584 x 584 grids (issue 4): CSV and markdown tables, growth exponents.
#   ./benchmarks/bench_scaling --out scaling      (see the header of bench_scaling.cpp)
add_executable(bench_scaling bench_scaling.cpp dense_baseline.cpp stream_triad.cpp peak_memory.cpp)
target_include_directories(bench_scaling PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_scaling PRIVATE dropgrid_generators dropgrid_process OpenMP::OpenMP_CXX)
dropgrid_target_defaults(bench_scaling)

# The design loop of `dropgrid design` (issue 15) on the truck and M37 examples.
#   ./benchmarks/bench_design --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_design bench_design.cpp benchmark_main.cpp)
target_include_directories(bench_design PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_design PRIVATE DROPGRID_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_design PRIVATE dropgrid_io dropgrid_generators dropgrid_process benchmark::benchmark OpenMP::OpenMP_CXX)
dropgrid_target_defaults(bench_design)

# Reading model files up to the 10⁶-DOF grid (issue 11): time and the peak memory of a read.
add_executable(bench_read bench_read.cpp benchmark_main.cpp)
target_include_directories(bench_read PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench_read PRIVATE dropgrid_io dropgrid_generators dropgrid_process benchmark::benchmark)
dropgrid_target_defaults(bench_read)

# The linear transient of issue 19 (../shared/cases/peers-transient), whole `dropgrid run`
# processes on one thread against the closed form or a tight run.
#   ./benchmarks/bench_peers --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
add_executable(bench_peers bench_peers.cpp benchmark_main.cpp)
target_include_directories(bench_peers PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_peers PRIVATE DROPGRID_EXE="$<TARGET_FILE:dropgrid>")
target_link_libraries(bench_peers PRIVATE dropgrid_io dropgrid_generators dropgrid_process benchmark::benchmark nlohmann_json::nlohmann_json)
add_dependencies(bench_peers dropgrid)
dropgrid_target_defaults(bench_peers)

# Sweeps (issue 14): 1,000 M37 drops in one `dropgrid sweep`, on --jobs 1 and 2.
#   ./benchmarks/bench_sweep --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
add_executable(bench_sweep bench_sweep.cpp benchmark_main.cpp)
target_include_directories(bench_sweep PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(bench_sweep PRIVATE DROPGRID_EXE="$<TARGET_FILE:dropgrid>"
                                                DROPGRID_M37="${PROJECT_SOURCE_DIR}/examples/m37/m37.yaml")
target_link_libraries(bench_sweep PRIVATE dropgrid_process benchmark::benchmark)
if(DROPGRID_SWEEP_MPI AND DROPGRID_MPIRUN)
  target_compile_definitions(bench_sweep PRIVATE DROPGRID_MPIRUN="${DROPGRID_MPIRUN}")
endif()
add_dependencies(bench_sweep dropgrid)
dropgrid_target_defaults(bench_sweep)
