# engine/platform: the windowed side's platform layer (the GLFW window and its input, swapchain presentation,
# the ImGui layer). Sits above render and vk; engine/app (the application shell) builds on it.
file(GLOB RTR_PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_platform STATIC ${RTR_PLATFORM_SOURCES})
target_link_libraries(rtr_platform PUBLIC rtr_vk rtr_core rtr_imgui glfw)
