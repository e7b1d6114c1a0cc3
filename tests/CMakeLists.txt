# Tests mirror the engine's modules: one GoogleTest executable per folder. ctest runs one process per test
# suite (tests/cmake/discover_suites.cmake), not one per test: a suite's fixtures, Vulkan contexts and
# renderers are made once per process, and failures are still reported by suite in ctest and by test name in
# the output and in the JUnit files under test-output/junit/.

set(RTR_TEST_ENV
    "RTR_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "RTR_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "RTR_SHARED_DIR=${RTR_SHARED_DIR}"
    "RTR_CLI=${CMAKE_BINARY_DIR}/rtr")
# Suites with more tests than this are split into parts (round robin) so that no entry holds the run up.
set(RTR_TESTS_PER_ENTRY 24 CACHE STRING "Largest number of tests one ctest entry runs")
# Suites of a few tests that each take many seconds (each runs rtr tens of times): one entry per test.
set(RTR_TEST_SPLIT_SUITES AllocationFailure)

# Headers every test file includes, compiled once per test executable.
set(RTR_TEST_PCH <gtest/gtest.h> <filesystem> <string> <vector> <memory> <optional> <functional> <map>)

# Sanitizer build (RTR_SANITIZE, see the top CMakeLists.txt): the run-time options (halt on the first
# report with exit code 99, leak detection, the suppressions) from tools/sanitizers/options.env, where
# each is explained; tools/dev.sh test --sanitize exports the same ones.
if(RTR_SANITIZE)
  set(san ${PROJECT_SOURCE_DIR}/tools/sanitizers)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${san}/options.env)
  file(STRINGS ${san}/options.env options REGEX "^[A-Z_]+=")
  foreach(option ${options})
    string(REPLACE "@DIR@" "${san}" option "${option}")
    list(APPEND RTR_TEST_ENV "${option}")
  endforeach()
endif()

# Every entry's environment, read by discover_suites.cmake.
set(RTR_TEST_ENV_FILE ${CMAKE_CURRENT_BINARY_DIR}/test_environment.txt)
file(WRITE ${RTR_TEST_ENV_FILE} "${RTR_TEST_ENV}")

# rtr_add_test_folder(<folder> <libs...>): builds tests/<folder>/*_test.cpp into rtr_<folder>_tests.
function(rtr_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target rtr_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} rtr_testsupport GTest::gtest GTest::gtest_main)
  target_precompile_headers(${target} PRIVATE ${RTR_TEST_PCH})
  set(entries ${CMAKE_CURRENT_BINARY_DIR}/${target}_entries.cmake)
  add_custom_command(
    TARGET ${target} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:${target}> -D PREFIX=${folder} -D OUT=${entries}
            -D ENV_FILE=${RTR_TEST_ENV_FILE} -D MAX_PER_ENTRY=${RTR_TESTS_PER_ENTRY}
            -D JUNIT_DIR=${CMAKE_BINARY_DIR}/test-output/junit -D COSTS=${CMAKE_CURRENT_SOURCE_DIR}/cmake/costs.txt
            "-DSPLIT_SUITES=${RTR_TEST_SPLIT_SUITES}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/discover_suites.cmake
    VERBATIM)
  # ctest reads the entries of every built executable; one that is not built yet is a failing entry that says so.
  set(include ${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake)
  file(WRITE ${include}
       "if(EXISTS [==[${entries}]==])\n  include([==[${entries}]==])\nelse()\n"
       "  add_test([==[${folder}.NOT_BUILT]==] [==[${CMAKE_COMMAND}]==] -E false)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include})
endfunction()

file(GLOB RTR_TESTSUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(FILTER RTR_TESTSUPPORT_SOURCES EXCLUDE REGEX "/(report_main|vk_fixture)\\.cpp$")
add_library(rtr_testsupport STATIC ${RTR_TESTSUPPORT_SOURCES})
target_include_directories(rtr_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtr_testsupport PUBLIC rtr_core GTest::gtest PRIVATE nlohmann_json::nlohmann_json)

# The image report (support/report.h): every test requires the fixture "report" (see rtr_add_test_folder),
# so ctest runs report.clear before any of them and report.write after all of them, also with -R.
# Comparisons go to ${CMAKE_BINARY_DIR}/test-output/report.d (RTR_BUILD_DIR, or RTR_REPORT_DIR when set);
# the page is ${CMAKE_BINARY_DIR}/test-output/report.html.
add_executable(rtr_test_report support/report_main.cpp)
target_link_libraries(rtr_test_report PRIVATE rtr_testsupport)
add_test(NAME report.clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_BINARY_DIR}/test-output/report.d
                                   ${CMAKE_BINARY_DIR}/test-output/report.html)
set_tests_properties(report.clear PROPERTIES FIXTURES_SETUP report)
add_test(NAME report.write COMMAND rtr_test_report ${CMAKE_BINARY_DIR}/test-output)
set_tests_properties(report.write PROPERTIES FIXTURES_CLEANUP report)

rtr_add_test_folder(core rtr_core rtr_oiio)
rtr_add_test_folder(gfx rtr_gfx)
rtr_add_test_folder(reference rtr_reference)
rtr_add_test_folder(shader rtr_shader)
rtr_add_test_folder(scene rtr_scene nlohmann_json::nlohmann_json)
# The Vulkan tests' fixture (support/vk_fixture.h), for the folders that test engine/vk directly.
add_library(rtr_testsupport_vk STATIC support/vk_fixture.cpp)
target_link_libraries(rtr_testsupport_vk PUBLIC rtr_testsupport rtr_vk GTest::gtest)

rtr_add_test_folder(vk rtr_vk rtr_builtin_shaders rtr_testsupport_vk)
rtr_add_test_folder(scenes rtr_render rtr_scene)
rtr_add_test_folder(cross rtr_render rtr_scene)
rtr_add_test_folder(cli rtr_core rtr_oiio)
rtr_add_test_folder(raster_rules rtr_vk rtr_shader rtr_reference)
rtr_add_test_folder(playground rtr_playground rtr_testsupport_vk)
# The GLSL interface blocks against their C++ mirrors (engine shaders, effects, the Shadertoy preamble).
rtr_add_test_folder(interface rtr_shader rtr_gfx rtr_playground)
rtr_add_test_folder(window rtr_app rtr_platform)
rtr_add_test_folder(view rtr_app rtr_platform)

# The fuzz harnesses: libFuzzer targets under RTR_FUZZ, corpus replays (fuzz.replay.NAME) in every build.
add_subdirectory(fuzz)

# The CLI tests run the built rtr binary.
if(TARGET rtr_cli_tests)
  add_dependencies(rtr_cli_tests rtr)
endif()
if(TARGET rtr_playground_tests)
  add_dependencies(rtr_playground_tests rtr)
endif()
if(TARGET rtr_window_tests)
  add_dependencies(rtr_window_tests rtr)
endif()
if(TARGET rtr_view_tests)
  add_dependencies(rtr_view_tests rtr)
endif()

# tools/dev.sh test --sanitize --ci builds only this: what CI's sanitizer step runs (the loaders', the
# reference's and the CLI's bad-input tests, and the fuzz corpus replays when tests/fuzz defines them).
add_custom_target(rtr_sanitize_ci)
add_dependencies(rtr_sanitize_ci rtr rtr_test_report rtr_core_tests rtr_reference_tests rtr_scene_tests
                 rtr_cli_tests)
if(TARGET rtr_fuzz_support)
  get_property(fuzz_targets DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/fuzz PROPERTY BUILDSYSTEM_TARGETS)
  list(FILTER fuzz_targets INCLUDE REGEX "^rtr_fuzz_replay_")
  if(fuzz_targets)
    add_dependencies(rtr_sanitize_ci ${fuzz_targets})
  endif()
endif()
