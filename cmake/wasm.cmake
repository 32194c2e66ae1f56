# The lab's WebAssembly build (preset wasm: Debian's emscripten 3.1.6 toolchain), included by
# CMakeLists.txt in place of the native build. It compiles the SAME source files as the native
# build, with the same layering (solverlab_layer), into one page, build/wasm/lab-page.html:
#   support/    all but build_info.cpp (it reports GSL's and SUNDIALS' versions)
#   problems/   all: every registered scene is in the lab
#   solvers/    the hand-written ones and Boost.Odeint's (header-only); not GSL's, not CVODE's,
#               and not the implicit Euler and midpoint rules, whose Newton solve factors a
#               band matrix with SUNDIALS' band LU (solvers/band_lu.cpp); solver_list.inc
#               leaves their registry lines out when SOLVERLAB_WITHOUT_GSL_SUNDIALS is defined
#   experiments/ the simulation loop (simulation.cpp) and the declared stability limits
#               (metrics/stability_functions.cpp, metrics/stability_theory.cpp)
#   lab/        the page's entry points (lab/lab_api.cpp) and the page itself (lab/page/)
# No -ffast-math (nor anything like it): the results are the native build's, to rounding
# of the same IEEE operations (tests/lab_browser_test.cpp holds them to 1e-12 relative).

# Emscripten's optimizer passes run in node and `require("acorn")`; Debian installs acorn in
# /usr/share/nodejs, which a node that is not Debian's does not search. Every link runs with
# NODE_PATH pointing there (a linker launcher), so no user's shell needs it.
find_path(SOLVERLAB_NODE_MODULES acorn/package.json PATHS /usr/share/nodejs /usr/lib/nodejs
          NO_CMAKE_FIND_ROOT_PATH NO_DEFAULT_PATH)
if(NOT SOLVERLAB_NODE_MODULES)
  message(FATAL_ERROR "wasm: node's acorn module (Debian package node-acorn, a dependency of "
                      "emscripten) was not found in /usr/share/nodejs; run scripts/setup.sh lab")
endif()
set(CMAKE_CXX_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=${SOLVERLAB_NODE_MODULES})

# Eigen and Boost are header-only; Emscripten's sysroot has neither, and adding /usr/include
# would pull in glibc's headers. A folder of links holds just those two libraries.
find_path(SOLVERLAB_EIGEN_DIR Eigen/Dense PATHS /usr/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
find_path(SOLVERLAB_BOOST_DIR boost/numeric/odeint.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH)
if(NOT SOLVERLAB_EIGEN_DIR OR NOT SOLVERLAB_BOOST_DIR)
  message(FATAL_ERROR "wasm: Eigen 3 and Boost headers are needed (scripts/setup.sh run)")
endif()
set(SOLVERLAB_WASM_HEADERS ${CMAKE_BINARY_DIR}/system-headers)
file(MAKE_DIRECTORY ${SOLVERLAB_WASM_HEADERS})
foreach(link Eigen unsupported)
  if(NOT EXISTS ${SOLVERLAB_WASM_HEADERS}/${link})
    file(CREATE_LINK ${SOLVERLAB_EIGEN_DIR}/${link} ${SOLVERLAB_WASM_HEADERS}/${link} SYMBOLIC)
  endif()
endforeach()
if(NOT EXISTS ${SOLVERLAB_WASM_HEADERS}/boost)
  file(CREATE_LINK ${SOLVERLAB_BOOST_DIR}/boost ${SOLVERLAB_WASM_HEADERS}/boost SYMBOLIC)
endif()

# uPlot, the page's plotting library, from npm (lab/package.json pins it; scripts/setup.sh lab
# runs `npm ci` in lab/): copied into the page, which then needs no network.
set(SOLVERLAB_UPLOT ${CMAKE_SOURCE_DIR}/lab/node_modules/uplot/dist)
if(NOT EXISTS ${SOLVERLAB_UPLOT}/uPlot.iife.min.js)
  message(FATAL_ERROR "wasm: uPlot is not installed in lab/node_modules; run scripts/setup.sh lab")
endif()
find_program(SOLVERLAB_NODE node REQUIRED)

add_library(solverlab_warnings INTERFACE)
target_compile_options(solverlab_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(SOLVERLAB_WERROR)
  target_compile_options(solverlab_warnings INTERFACE -Werror)
endif()
# Exceptions (UsageError, a solver's failure) are part of the code's contract: WebAssembly's
# own exception handling (Chromium 95 and later), on every compile and the link.
add_compile_options(-fwasm-exceptions)
add_link_options(-fwasm-exceptions)

solverlab_layer(support SOURCES support/*.cpp EXCLUDE ".*/support/build_info\\.cpp$")
target_include_directories(solverlab_support SYSTEM PUBLIC ${SOLVERLAB_WASM_HEADERS})
target_compile_definitions(solverlab_support PUBLIC SOLVERLAB_WITHOUT_GSL_SUNDIALS)
solverlab_layer(problems SOURCES problems/*.cpp BELOW solverlab_support)
solverlab_layer(solvers SOURCES solvers/*.cpp solvers/references/*.cpp BELOW solverlab_problems
  EXCLUDE ".*/solvers/references/(gsl_|cvode)[^/]*\\.cpp$" ".*/solvers/(band_lu|newton|implicit_euler|implicit_midpoint|source_headers)\\.cpp$")
set_source_files_properties(${CMAKE_SOURCE_DIR}/solvers/references/odeint_rosenbrock4.cpp
  PROPERTIES COMPILE_OPTIONS "-std=c++17")
solverlab_layer(experiments SOURCES experiments/simulation.cpp experiments/metrics/stability_functions.cpp
  experiments/metrics/stability_theory.cpp BELOW solverlab_solvers)

# The module: lab/lab_api.cpp's C functions, the wasm embedded in the JavaScript
# (SINGLE_FILE: the page opens from file://, where a separate .wasm cannot be fetched;
# WASM_ASYNC_COMPILATION=0: the module is ready when createSolverlab returns, so a headless
# browser's virtual time, which does not wait for a background compile, sees the runs).
add_executable(solverlab_lab_module lab/lab_api.cpp)
target_include_directories(solverlab_lab_module PRIVATE ${CMAKE_BINARY_DIR}/layers/lab)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/layers/lab)
if(NOT EXISTS ${CMAKE_BINARY_DIR}/layers/lab/lab)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/lab ${CMAKE_BINARY_DIR}/layers/lab/lab SYMBOLIC)
endif()
target_link_libraries(solverlab_lab_module PRIVATE solverlab_experiments solverlab_warnings)
set_target_properties(solverlab_lab_module PROPERTIES OUTPUT_NAME lab_module SUFFIX .js)
target_link_options(solverlab_lab_module PRIVATE -sSINGLE_FILE=1 -sMODULARIZE=1
  -sEXPORT_NAME=createSolverlab -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -sWASM_ASYNC_COMPILATION=0
  "-sEXPORTED_FUNCTIONS=_lab_catalog,_lab_run,_lab_frames,_lab_step_seconds,_malloc,_free"
  "-sEXPORTED_RUNTIME_METHODS=cwrap,UTF8ToString")

# The page: lab/page/lab.html with its script, style, uPlot and the module inlined
# (lab/page/assemble.js). `solverlab lab` fills in the claims and writes DIR/lab.html.
file(GLOB SOLVERLAB_LAB_PAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lab/page/*)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/lab-page.html
  COMMAND ${SOLVERLAB_NODE} ${CMAKE_SOURCE_DIR}/lab/page/assemble.js ${CMAKE_SOURCE_DIR}/lab/page
          ${SOLVERLAB_UPLOT} $<TARGET_FILE:solverlab_lab_module> ${CMAKE_BINARY_DIR}/lab-page.html
  DEPENDS solverlab_lab_module ${SOLVERLAB_LAB_PAGE_SOURCES}
  COMMENT "Assembling the lab page")
add_custom_target(solverlab_lab_page ALL DEPENDS ${CMAKE_BINARY_DIR}/lab-page.html)
