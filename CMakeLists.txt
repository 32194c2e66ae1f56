cmake_minimum_required(VERSION 3.25)
project(solverlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when installed, caches compiled objects (scripts/test.sh's quick-start walk builds
# a fresh clone a second time); it changes no flag and no result. With the precompiled
# header below, ccache hits only with sloppiness pch_defines,time_macros (its manual,
# "Precompiled headers"; no file here uses __DATE__ or __TIME__), set for these compiles
# only, and, with clang, PCH files without timestamps (-fno-pch-timestamp, below). GCC's
# .gch is not byte-reproducible: the objects that use it hit because the .gch itself
# comes from the cache.
option(SOLVERLAB_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(CCACHE_PROGRAM ccache)
if(SOLVERLAB_USE_CCACHE AND CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
      ${CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)

# One copy of the code in an install: with SOLVERLAB_SHARED_LAYERS (the release preset) each
# layer is a shared library, which the installed binary and a consumer both load, instead of
# a static archive whose code the binary holds again (22.7 MB installed, against under 10).
# -fno-semantic-interposition lets GCC inline within a library as within a static one
# (with -fPIC alone every exported function stays interposable, so not inlined).
option(SOLVERLAB_SHARED_LAYERS "Build each layer as a shared library" OFF)
if(SOLVERLAB_SHARED_LAYERS)
  set(SOLVERLAB_LAYER_TYPE SHARED)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
else()
  set(SOLVERLAB_LAYER_TYPE STATIC)
endif()

# The layers, one library each, linked only downward (docs/architecture.md):
#   support <- problems <- solvers <- experiments <- reports <- cli
# A layer compiles against its own folder and the layers below it, and nothing else: its
# include path is a folder of links made here (build/layers/<layer>/<folder> -> the source
# folder), so an upward #include is "No such file or directory", a build error.
# Globbing keeps 'add a solver' to one new file plus one registration line.
set(SOLVERLAB_LAYERS)
function(solverlab_layer layer)
  cmake_parse_arguments(L "" "" "SOURCES;BELOW;EXCLUDE" ${ARGN})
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
  list(FILTER sources EXCLUDE REGEX ".*/cli/main\\.cpp$|.*/support/counting_new\\.cpp$")
  foreach(pattern ${L_EXCLUDE})  # regular expressions of files left out (the wasm build's)
    list(FILTER sources EXCLUDE REGEX "${pattern}")
  endforeach()
  add_library(solverlab_${layer} ${SOLVERLAB_LAYER_TYPE} ${sources})
  if(SOLVERLAB_SHARED_LAYERS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(solverlab_${layer} PRIVATE -fno-semantic-interposition)
  endif()
  # One define for every layer (not solverlab_<layer>_EXPORTS): the layers share one
  # precompiled header, which GCC refuses where the defines differ.
  set_target_properties(solverlab_${layer} PROPERTIES DEFINE_SYMBOL solverlab_EXPORTS)
  # Installed, every layer's headers sit in one folder, include/solverlab/<folder>/, so
  # `#include "solvers/solver.h"` reads the same in a program built against the package.
  target_include_directories(solverlab_${layer} PUBLIC $<BUILD_INTERFACE:${root}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/solverlab>)
  target_link_libraries(solverlab_${layer} PUBLIC ${L_BELOW} PRIVATE $<BUILD_INTERFACE:solverlab_warnings>)
  set_target_properties(solverlab_${layer} PROPERTIES EXPORT_NAME ${layer})
  set(SOLVERLAB_LAYERS ${SOLVERLAB_LAYERS} solverlab_${layer} PARENT_SCOPE)
endfunction()

# The WebAssembly build of the lab (preset wasm, Emscripten's toolchain): the same sources
# of support/, problems/, solvers/ and the experiments the lab needs, compiled into the
# lab page; GSL and SUNDIALS stay native-only (cmake/wasm.cmake says which files).
if(EMSCRIPTEN)
  include(cmake/wasm.cmake)
  return()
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
find_package(nlohmann_json 3 REQUIRED)  # plan files (experiments/plan.cpp)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)  # optional: benchmarks/ is built when it is installed
find_program(GNUPLOT_EXECUTABLE gnuplot)
if(NOT GNUPLOT_EXECUTABLE)
  message(WARNING "gnuplot not found: the suite will write data and scripts but no figures")
endif()

add_library(solverlab_warnings INTERFACE)
target_compile_options(solverlab_warnings INTERFACE -Wall -Wextra -Wpedantic)
# -Werror where CI builds (scripts/test.sh passes -DSOLVERLAB_WERROR=ON for the release,
# asan and fuzz builds), off by default: a newer compiler's new warning must not break the
# build of someone who only wants to run solverlab (scripts/main.sh uses the release preset).
option(SOLVERLAB_WERROR "Treat compiler warnings as errors (CI)" OFF)
if(SOLVERLAB_WERROR)
  target_compile_options(solverlab_warnings INTERFACE -Werror)
endif()
# GCC 12 reports memcpy overlaps, reads and sizes beyond an object and out-of-bounds
# offsets inside libstdc++'s own std::string code once it has inlined it at -O2 and above
# (`"x" + s`, a std::string member moved by push_back): false positives (GCC bugs 105329,
# 105651, 107852), which come and go with inlining (the precompiled header moved them from
# one file to another), at compile time and at solverlab's LTO link alike. On GCC 12 these
# four are off; out-of-bounds access is still caught at run time by the asan build
# (-D_GLIBCXX_ASSERTIONS, AddressSanitizer) and at compile time by clang (the fuzz build).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set(SOLVERLAB_GCC12_QUIET -Wno-restrict -Wno-stringop-overflow -Wno-stringop-overread
      -Wno-array-bounds)
  target_compile_options(solverlab_warnings INTERFACE ${SOLVERLAB_GCC12_QUIET})
endif()

solverlab_layer(support SOURCES support/*.cpp)
target_link_libraries(solverlab_support PUBLIC Eigen3::Eigen Boost::headers GSL::gsl)
solverlab_layer(problems SOURCES problems/*.cpp BELOW solverlab_support)
solverlab_layer(solvers SOURCES solvers/*.cpp solvers/references/*.cpp BELOW solverlab_problems)
target_link_libraries(solverlab_solvers PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
  SUNDIALS::sunmatrixdense SUNDIALS::sunmatrixband SUNDIALS::sunlinsoldense
  SUNDIALS::sunlinsolband SUNDIALS::sunnonlinsolnewton SUNDIALS::sunnonlinsolfixedpoint)
# Each solver's opening comment (its formula, order, cost and source), as data: generated at
# build time from the solver files themselves into a fragment that only solvers/source_headers.cpp
# includes (solver_source_header(), shown on the report's solver cards).
file(GLOB SOLVERLAB_SOLVER_PATHS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/solvers/*.cpp
     ${CMAKE_SOURCE_DIR}/solvers/references/*.cpp)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/generated/solver_headers.inc
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/solver_headers.inc -P ${CMAKE_SOURCE_DIR}/cmake/solver_headers.cmake
  DEPENDS ${SOLVERLAB_SOLVER_PATHS} ${CMAKE_SOURCE_DIR}/cmake/solver_headers.cmake
  COMMENT "Collecting the solvers' header comments")
target_sources(solverlab_solvers PRIVATE ${CMAKE_BINARY_DIR}/generated/solver_headers.inc)
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/source_headers.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated
  OBJECT_DEPENDS ${CMAKE_BINARY_DIR}/generated/solver_headers.inc)
solverlab_layer(experiments SOURCES experiments/*.cpp experiments/metrics/*.cpp experiments/claims/*.cpp
                experiments/scene_uses/*.cpp
                BELOW solverlab_solvers)
# Header-only, used inside experiments/plan.cpp alone: not part of the installed interface.
target_link_libraries(solverlab_experiments PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
solverlab_layer(reports SOURCES reports/*.cpp BELOW solverlab_experiments)
solverlab_layer(cli SOURCES cli/*.cpp BELOW solverlab_reports)
target_link_libraries(solverlab_cli PUBLIC CLI11::CLI11)
# `solverlab lab` copies the lab page that the wasm build (preset wasm, cmake/wasm.cmake) made;
# it looks beside the binary when installed (share/solverlab/) and then here.
set(SOLVERLAB_LAB_PAGE ${CMAKE_SOURCE_DIR}/build/wasm/lab-page.html CACHE FILEPATH
    "The wasm build's lab page, for `solverlab lab`")
set_source_files_properties(${CMAKE_SOURCE_DIR}/cli/command_lab.cpp PROPERTIES
  COMPILE_DEFINITIONS "SOLVERLAB_LAB_PAGE=\"${SOLVERLAB_LAB_PAGE}\"")
# Boost 1.74's uBLAS (rosenbrock4's state and Jacobian types) calls std::allocator::construct,
# removed in C++20: that one file is compiled as C++17 (same libstdc++ ABI).
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/references/odeint_rosenbrock4.cpp
  PROPERTIES COMPILE_OPTIONS "-std=c++17")
# Eigen's headers are most of what a solver or scene file costs to compile (solvers/rk4.cpp:
# the bulk of its compile time is parsing <Eigen/Dense>): problems/, solvers/ and experiments/
# include them in nearly every file (problems/problem.h), so those three share one
# precompiled header, built once in solverlab_problems (the layers compile with identical
# flags, which REUSE_FROM needs). support/ (one file) and cli/ (half its files) do without.
# The header holds Eigen only, never a project header, so the layering above is unchanged.
option(SOLVERLAB_PCH "Precompile Eigen's headers for the layers that include them" ON)
if(SOLVERLAB_PCH)
  target_precompile_headers(solverlab_problems PRIVATE <Eigen/Dense> <Eigen/SparseCore>)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")  # the same flags for every user of the PCH
    foreach(layer solverlab_problems solverlab_solvers solverlab_experiments)
      target_compile_options(${layer} PRIVATE "SHELL:-Xclang -fno-pch-timestamp")
    endforeach()
  endif()
  target_precompile_headers(solverlab_solvers REUSE_FROM solverlab_problems)
  target_precompile_headers(solverlab_experiments REUSE_FROM solverlab_problems)
  # A header precompiled as C++20 is unusable in the one C++17 file.
  set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/references/odeint_rosenbrock4.cpp
    PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
# Everything, for the programs above every layer (tests, benchmarks, fuzz targets), which
# may also include their own folders from the source root.
# Installed and exported as solverlab::core (the install rules below); solverlab::core is
# also its name here.
add_library(solverlab_core INTERFACE)
add_library(solverlab::core ALIAS solverlab_core)
target_link_libraries(solverlab_core INTERFACE solverlab_cli)
target_include_directories(solverlab_core INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
target_compile_features(solverlab_core INTERFACE cxx_std_20)  # the headers are C++20
set_target_properties(solverlab_core PROPERTIES EXPORT_NAME core)

# What produced a report, in two generated headers that only support/build_info.cpp
# includes (so neither a re-configure nor a commit rebuilds anything else): the version,
# build type and flags at configure time, and the commit at every build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" SOLVERLAB_BUILD_TYPE_UPPER)
set(SOLVERLAB_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SOLVERLAB_BUILD_TYPE_UPPER}}")
string(STRIP "${SOLVERLAB_CXX_FLAGS}" SOLVERLAB_CXX_FLAGS)
string(REGEX REPLACE "  +" " " SOLVERLAB_CXX_FLAGS "${SOLVERLAB_CXX_FLAGS}")  # one space between flags
configure_file(support/build_config.h.in ${CMAKE_BINARY_DIR}/generated/build_config.h @ONLY)
add_custom_target(solverlab_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/build_commit.h
          -P ${CMAKE_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/build_commit.h
  COMMENT "Recording the commit being built")
add_dependencies(solverlab_support solverlab_build_commit)
set_source_files_properties(${CMAKE_SOURCE_DIR}/support/build_info.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated)

# The counting operator new (support/allocation_counter.h): in the solverlab program and the
# test binary, so that `solverlab check` and the tests can count a step's allocations; never
# in a library (a program linking the package keeps its own allocator).
add_library(solverlab_counting_new OBJECT support/counting_new.cpp)
target_link_libraries(solverlab_counting_new PRIVATE solverlab_support solverlab_warnings)
add_executable(solverlab cli/main.cpp)
target_link_libraries(solverlab PRIVATE solverlab_cli solverlab_counting_new solverlab_warnings)

# One-definition-rule check, a build of its own (preset odr; scripts/test.sh builds it once):
# every object carries GCC's LTO bytecode and the solverlab binary is linked with LTO, where
# GCC compares every type's definitions across translation units; -Werror=odr makes a type
# defined twice with different members (as EnergyTrace once was) a build error. Off by
# default and in the release preset: with it every link, a consumer's included, is a
# whole-program LTO link (a consumer's: 76 s instead of under 1 s), and the installed archives carry the
# bytecode (docs/architecture.md, "Build times"). The objects are slim (bytecode only, GCC's
# default; CMake's INTERPROCEDURAL_OPTIMIZATION: -flto=auto -fno-fat-lto-objects, archived
# with gcc-ar so that the archives index the bytecode), so every program of this build links
# with LTO too (the tests and benchmarks, defined below, by CMAKE_INTERPROCEDURAL_OPTIMIZATION).
option(SOLVERLAB_ODR_CHECK "Link solverlab with -flto -Werror=odr (GCC)" OFF)
if(SOLVERLAB_ODR_CHECK AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_target_properties(${SOLVERLAB_LAYERS} solverlab_counting_new solverlab PROPERTIES
    INTERPROCEDURAL_OPTIMIZATION ON)
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  # The LTO link compiles the program again and warns again, with the warning flags of the
  # link line, not those the objects were compiled with.
  target_link_options(solverlab PRIVATE -Werror=odr -Wall -Wextra ${SOLVERLAB_GCC12_QUIET})
  if(SOLVERLAB_WERROR)
    target_link_options(solverlab PRIVATE -Werror)
  endif()
endif()

# `cmake --install build/release --prefix P`: the solverlab program, every layer's
# library (shared in the release preset) and headers (include/solverlab/<folder>/), and the package solverlab, whose
# solverlab::core is what tests and benchmarks link here: find_package(solverlab) in
# another project (examples/consumer/, which CI builds against a scratch prefix).
set(SOLVERLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/solverlab)
install(TARGETS solverlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SOLVERLAB_LAB_PAGE} DESTINATION ${CMAKE_INSTALL_DATADIR}/solverlab OPTIONAL)
install(TARGETS ${SOLVERLAB_LAYERS} solverlab_core EXPORT solverlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(layer ${SOLVERLAB_LAYERS})
  string(REPLACE "solverlab_" "" folder ${layer})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/solverlab/${folder}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT solverlabTargets NAMESPACE solverlab:: DESTINATION ${SOLVERLAB_CMAKE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/solverlabConfig.cmake.in
  ${CMAKE_BINARY_DIR}/generated/solverlabConfig.cmake INSTALL_DESTINATION ${SOLVERLAB_CMAKE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/solverlabConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/solverlabConfig.cmake
        ${CMAKE_BINARY_DIR}/generated/solverlabConfigVersion.cmake DESTINATION ${SOLVERLAB_CMAKE_DIR})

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
