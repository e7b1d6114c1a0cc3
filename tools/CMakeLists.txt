# The raw-Vulkan spheres program (no engine code) that `rtr bench --compare-raw` measures against.
add_subdirectory(rawbench)

# The rtr CLI: one translation unit per subcommand. Built as build/rtr.
file(GLOB RTR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rtr/*.cpp)
add_executable(rtr ${RTR_CLI_SOURCES})
target_link_libraries(rtr PRIVATE rtr_app rtr_platform rtr_render rtr_playground rtr_scene rtr_core CLI11::CLI11 nlohmann_json::nlohmann_json rtr_rawbench)
set_target_properties(rtr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

