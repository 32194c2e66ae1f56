cmake_minimum_required(VERSION 3.25)
project(solverlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every dependency comes from Debian's packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(GSL 2.7 REQUIRED)
# SUNDIALS CVODE (Debian libsundials-dev 6.4): the cvode-bdf and cvode-adams references.
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunmatrixband
  sunlinsoldense sunlinsolband sunnonlinsolnewton sunnonlinsolfixedpoint)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)  # optional: benchmarks/ is built when it is installed
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found: the suite will write data and scripts but no figures")
endif()

add_library(solverlab_warnings INTERFACE)
target_compile_options(solverlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The core: problems, solvers (hand-written and references) and experiments.
# Globbing keeps 'add a solver' to one new file plus one registration line.
file(GLOB SOLVERLAB_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/problems/*.cpp
  ${CMAKE_SOURCE_DIR}/solvers/*.cpp
  ${CMAKE_SOURCE_DIR}/solvers/references/*.cpp
  ${CMAKE_SOURCE_DIR}/experiments/*.cpp
  ${CMAKE_SOURCE_DIR}/experiments/claims/*.cpp
  ${CMAKE_SOURCE_DIR}/reports/*.cpp)
list(FILTER SOLVERLAB_CORE_SOURCES EXCLUDE REGEX ".*/experiments/main\\.cpp$")
add_library(solverlab_core STATIC ${SOLVERLAB_CORE_SOURCES})
# Boost 1.74's uBLAS (rosenbrock4's state and Jacobian types) calls std::allocator::construct,
# removed in C++20: that one file is compiled as C++17 (same libstdc++ ABI).
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/references/odeint_rosenbrock4.cpp
  PROPERTIES COMPILE_OPTIONS "-std=c++17")
target_include_directories(solverlab_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(solverlab_core
  PUBLIC Eigen3::Eigen Boost::headers GSL::gsl SUNDIALS::cvode SUNDIALS::nvecserial
    SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixband SUNDIALS::sunlinsoldense
    SUNDIALS::sunlinsolband SUNDIALS::sunnonlinsolnewton SUNDIALS::sunnonlinsolfixedpoint
  PRIVATE solverlab_warnings)
# What produced a report: the commit (at configure time) and the flags.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  OUTPUT_VARIABLE SOLVERLAB_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SOLVERLAB_GIT_COMMIT)
  set(SOLVERLAB_GIT_COMMIT "unknown")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" SOLVERLAB_BUILD_TYPE_UPPER)
target_compile_definitions(solverlab_core PUBLIC
  SOLVERLAB_VERSION="${PROJECT_VERSION}"
  SOLVERLAB_GIT_COMMIT="${SOLVERLAB_GIT_COMMIT}"
  SOLVERLAB_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SOLVERLAB_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SOLVERLAB_BUILD_TYPE_UPPER}}")

add_executable(solverlab experiments/main.cpp)
target_link_libraries(solverlab PRIVATE solverlab_core solverlab_warnings)

# One-definition-rule check: every object also carries GCC's LTO bytecode (fat objects, so
# the tests still link normally), and the solverlab binary is linked with LTO, where GCC
# compares every type's definitions across translation units; -Werror=odr makes a type
# defined twice with different members (as EnergyTrace once was) a build error.
option(SOLVERLAB_ODR_CHECK "Link solverlab with -flto -Werror=odr (GCC)" OFF)
if(SOLVERLAB_ODR_CHECK AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(solverlab_core PRIVATE -flto=auto -ffat-lto-objects)
  target_compile_options(solverlab PRIVATE -flto=auto -ffat-lto-objects)
  target_link_options(solverlab PRIVATE -flto=auto -Werror=odr)
endif()

enable_testing()
add_subdirectory(tests)
option(SOLVERLAB_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
if(SOLVERLAB_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
endif()
if(benchmark_FOUND)
  add_subdirectory(benchmarks)
else()
  message(STATUS "Google Benchmark not found: benchmarks/ is not built")
endif()
