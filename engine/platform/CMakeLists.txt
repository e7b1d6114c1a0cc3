# engine/platform: the windowed side (GLFW window and input, swapchain presentation, the ImGui overlay,
# and the viewer's session/panels). Sits above render and playground; nothing below links it.
file(GLOB RTR_PLATFORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_platform STATIC ${RTR_PLATFORM_SOURCES})
target_link_libraries(rtr_platform PUBLIC rtr_render rtr_playground rtr_vk rtr_core rtr_imgui glfw)
