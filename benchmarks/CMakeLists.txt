# Google Benchmark programs (Debian's libbenchmark-dev). Not run by ctest: timing is a
# measurement, not a test.
add_executable(solverlab_problem_bench rope_chain_f_bench.cpp)
target_link_libraries(solverlab_problem_bench PRIVATE solverlab_core solverlab_warnings
                      benchmark::benchmark)

# solverlab_bench: time per step of the hand-written solvers against Boost.Odeint
# and GSL, f alone, a triad bandwidth probe and the inverse-mass comparison. Run it with
# scripts/bench.sh (docs/performance.md).
add_executable(solverlab_bench solverlab_bench.cpp rosenbrock4_step.cpp)
# Boost 1.74's uBLAS needs C++17 (as solvers/references/odeint_rosenbrock4.cpp).
set_source_files_properties(rosenbrock4_step.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_link_libraries(solverlab_bench PRIVATE solverlab_core solverlab_warnings benchmark::benchmark)
add_executable(solverlab_bench_summary bench_summary.cpp)
target_link_libraries(solverlab_bench_summary PRIVATE solverlab_core solverlab_warnings)
