file(GLOB SOLVERLAB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# solverlab_counting_new (support/counting_new.cpp) replaces global operator new/delete for the
# whole binary. The README's
# "Add your own problem" example (the scene and its suite uses) is compiled in, so that its
# scene_declarations_test can register it and check that it reaches the suite; once a user has
# copied it into problems/ and experiments/scene_uses/ (as scripts/example_scene_walk.sh does),
# those layers compile it and the tests find it registered.
set(SOLVERLAB_EXAMPLE_SCENE ${CMAKE_SOURCE_DIR}/examples/planar_pendulum/planar_pendulum.cpp
    ${CMAKE_SOURCE_DIR}/examples/planar_pendulum/planar_pendulum_uses.cpp)
if(EXISTS ${CMAKE_SOURCE_DIR}/problems/planar_pendulum.cpp)
  set(SOLVERLAB_EXAMPLE_SCENE)
endif()
add_executable(solverlab_tests ${SOLVERLAB_TEST_SOURCES} ${SOLVERLAB_EXAMPLE_SCENE})
target_link_libraries(solverlab_tests PRIVATE solverlab_core solverlab_counting_new solverlab_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(solverlab_tests PRIVATE SOLVERLAB_BINARY="$<TARGET_FILE:solverlab>"
  SOLVERLAB_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/suite_cache" SOLVERLAB_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The lab's browser tests open the wasm build's page (CMakeLists.txt: SOLVERLAB_LAB_PAGE).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lab_browser_test.cpp PROPERTIES
  COMPILE_DEFINITIONS "SOLVERLAB_LAB_PAGE=\"${SOLVERLAB_LAB_PAGE}\"")
add_dependencies(solverlab_tests solverlab)
include(GoogleTest)
# Browser* tests need Chromium (they skip without it): label `browser`, so `ctest -LE browser`
# leaves them out. Suite* tests run the suite binary: label `suite`.
gtest_discover_tests(solverlab_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-Browser*:Suite*")
gtest_discover_tests(solverlab_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Suite*"
  PROPERTIES LABELS suite TIMEOUT 900)
gtest_discover_tests(solverlab_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "Browser*"
  PROPERTIES LABELS browser TIMEOUT 900)
# Every unit test again, in one process with a twin (the same entry under another name) of
# solvers the experiments choose by kind registered at start-up (tests/twin_solver_test.cpp):
# a solver with the same properties as another must not break a test about that other. (In
# one process the tests share one working folder, tests/cli_helpers.h: each writes its own
# file names there.) About 5 minutes on one core.
add_test(NAME TwinSolvers.EveryUnitTestPassesWithTwinsRegistered
  COMMAND solverlab_tests --gtest_filter=-Suite*:Browser*)
set_tests_properties(TwinSolvers.EveryUnitTestPassesWithTwinsRegistered PROPERTIES
  ENVIRONMENT "SOLVERLAB_TEST_TWINS=euler,rk4,velocity-verlet,symplectic-euler,odeint-mclachlan4,odeint-dopri5"
  LABELS twin TIMEOUT 1800)
