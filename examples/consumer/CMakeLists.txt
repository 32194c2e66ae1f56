# A program that uses solverlab as a library, outside solverlab's build: it finds the
# installed package, links solverlab::core and registers its own integrator (main.cpp).
#   cmake --install build/release --prefix /tmp/solverlab
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=/tmp/solverlab
#   cmake --build /tmp/consumer && /tmp/consumer/consumer
# scripts/test.sh does exactly this against a scratch prefix.
cmake_minimum_required(VERSION 3.25)
project(solverlab_consumer LANGUAGES CXX)

find_package(solverlab 0.1 REQUIRED)  # and, through it, Eigen, Boost, GSL and SUNDIALS

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE solverlab::core)  # C++20, headers, every layer
