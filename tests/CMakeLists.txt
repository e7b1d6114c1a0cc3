# Tests mirror the engine's modules: one GoogleTest executable per folder, each test its own ctest entry.
include(GoogleTest)

set(RTR_TEST_ENV
    "RTR_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "RTR_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "RTR_SHARED_DIR=${RTR_SHARED_DIR}"
    "RTR_CLI=${CMAKE_BINARY_DIR}/rtr")

# rtr_add_test_folder(<folder> <libs...>): builds tests/<folder>/*_test.cpp into rtr_<folder>_tests.
function(rtr_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target rtr_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} rtr_testsupport GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST TEST_PREFIX "${folder}." PROPERTIES ENVIRONMENT
                       "${RTR_TEST_ENV}")
endfunction()

file(GLOB RTR_TESTSUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rtr_testsupport STATIC ${RTR_TESTSUPPORT_SOURCES})
target_include_directories(rtr_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtr_testsupport PUBLIC rtr_core GTest::gtest)

rtr_add_test_folder(core rtr_core)
rtr_add_test_folder(gfx rtr_gfx)
rtr_add_test_folder(reference rtr_reference)
rtr_add_test_folder(shader rtr_shader)
rtr_add_test_folder(scene rtr_scene nlohmann_json::nlohmann_json)
rtr_add_test_folder(vk rtr_vk rtr_builtin_shaders)
rtr_add_test_folder(scenes rtr_render rtr_scene)
rtr_add_test_folder(cli rtr_core)

# The CLI tests run the built rtr binary.
if(TARGET rtr_cli_tests)
  add_dependencies(rtr_cli_tests rtr)
endif()
