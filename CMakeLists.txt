cmake_minimum_required(VERSION 3.25)
project(solverlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when installed, caches compiled objects (scripts/test.sh's quick-start walk builds
# a fresh clone a second time); it changes no flag and no result.
option(SOLVERLAB_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(CCACHE_PROGRAM ccache)
if(SOLVERLAB_USE_CCACHE AND CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every dependency comes from Debian's packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(GSL 2.7 REQUIRED)
# SUNDIALS CVODE (Debian libsundials-dev 6.4): the cvode-bdf and cvode-adams references.
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunmatrixband
  sunlinsoldense sunlinsolband sunnonlinsolnewton sunnonlinsolfixedpoint)
# CLI11 (Debian libcli11-dev 2.1, header-only): the command line of cli/.
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)  # optional: benchmarks/ is built when it is installed
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found: the suite will write data and scripts but no figures")
endif()

add_library(solverlab_warnings INTERFACE)
target_compile_options(solverlab_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The layers, one static library each, linked only downward (docs/architecture.md):
#   support <- problems <- solvers <- experiments <- reports <- cli
# A layer compiles against its own folder and the layers below it, and nothing else: its
# include path is a folder of links made here (build/layers/<layer>/<folder> -> the source
# folder), so an upward #include is "No such file or directory", a build error.
# Globbing keeps 'add a solver' to one new file plus one registration line.
set(SOLVERLAB_LAYERS)
function(solverlab_layer layer)
  cmake_parse_arguments(L "" "" "SOURCES;BELOW" ${ARGN})
  set(root ${CMAKE_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root})
  if(NOT EXISTS ${root}/${layer})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${layer} ${root}/${layer} SYMBOLIC)
  endif()
  set(globs)
  foreach(pattern ${L_SOURCES})
    list(APPEND globs ${CMAKE_SOURCE_DIR}/${pattern})
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${globs})
  list(FILTER sources EXCLUDE REGEX ".*/cli/main\\.cpp$")
  add_library(solverlab_${layer} STATIC ${sources})
  target_include_directories(solverlab_${layer} PUBLIC ${root})
  target_link_libraries(solverlab_${layer} PUBLIC ${L_BELOW} PRIVATE solverlab_warnings)
  set(SOLVERLAB_LAYERS ${SOLVERLAB_LAYERS} solverlab_${layer} PARENT_SCOPE)
endfunction()
solverlab_layer(support SOURCES support/*.cpp)
target_link_libraries(solverlab_support PUBLIC Eigen3::Eigen Boost::headers GSL::gsl)
solverlab_layer(problems SOURCES problems/*.cpp BELOW solverlab_support)
solverlab_layer(solvers SOURCES solvers/*.cpp solvers/references/*.cpp BELOW solverlab_problems)
target_link_libraries(solverlab_solvers PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixband SUNDIALS::sunlinsoldense
  SUNDIALS::sunlinsolband SUNDIALS::sunnonlinsolnewton SUNDIALS::sunnonlinsolfixedpoint)
solverlab_layer(experiments SOURCES experiments/*.cpp experiments/metrics/*.cpp experiments/claims/*.cpp
                BELOW solverlab_solvers)
solverlab_layer(reports SOURCES reports/*.cpp BELOW solverlab_experiments)
solverlab_layer(cli SOURCES cli/*.cpp BELOW solverlab_reports)
target_link_libraries(solverlab_cli PUBLIC CLI11::CLI11)
# Boost 1.74's uBLAS (rosenbrock4's state and Jacobian types) calls std::allocator::construct,
# removed in C++20: that one file is compiled as C++17 (same libstdc++ ABI).
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/references/odeint_rosenbrock4.cpp
  PROPERTIES COMPILE_OPTIONS "-std=c++17")
# Everything, for the programs above every layer (tests, benchmarks, fuzz targets), which
# may also include their own folders from the source root.
add_library(solverlab_core INTERFACE)
target_link_libraries(solverlab_core INTERFACE solverlab_cli)
target_include_directories(solverlab_core INTERFACE ${CMAKE_SOURCE_DIR})

# What produced a report, in two generated headers that only support/build_info.cpp
# includes (so neither a re-configure nor a commit rebuilds anything else): the version,
# build type and flags at configure time, and the commit at every build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SOLVERLAB_BUILD_TYPE_UPPER)
set(SOLVERLAB_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SOLVERLAB_BUILD_TYPE_UPPER}}")
string(STRIP "${SOLVERLAB_CXX_FLAGS}" SOLVERLAB_CXX_FLAGS)
configure_file(support/build_config.h.in ${CMAKE_BINARY_DIR}/generated/build_config.h @ONLY)
add_custom_target(solverlab_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/build_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_commit.h
  COMMENT "Recording the commit being built")
add_dependencies(solverlab_support solverlab_build_commit)
set_source_files_properties(${CMAKE_SOURCE_DIR}/support/build_info.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated)

add_executable(solverlab cli/main.cpp)
target_link_libraries(solverlab PRIVATE solverlab_cli solverlab_warnings)

# One-definition-rule check: every object also carries GCC's LTO bytecode (fat objects, so
# the tests still link normally), and the solverlab binary is linked with LTO, where GCC
# compares every type's definitions across translation units; -Werror=odr makes a type
# defined twice with different members (as EnergyTrace once was) a build error.
option(SOLVERLAB_ODR_CHECK "Link solverlab with -flto -Werror=odr (GCC)" OFF)
if(SOLVERLAB_ODR_CHECK AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  foreach(layer ${SOLVERLAB_LAYERS})
    target_compile_options(${layer} PRIVATE -flto=auto -ffat-lto-objects)
  endforeach()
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
