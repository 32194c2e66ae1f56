# Google Benchmark programs (Debian's libbenchmark-dev). Not run by ctest: timing is a
# measurement, not a test.
add_executable(solverlab_problem_bench rope_chain_f_bench.cpp)
target_link_libraries(solverlab_problem_bench PRIVATE solverlab_core solverlab_warnings
                      benchmark::benchmark)
