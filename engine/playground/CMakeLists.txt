# engine/playground: the shader playground's engine side (Shadertoy mode: preamble, uniforms, the Image
# pass on Vulkan, headless frames). Links only downward: vk, shader, gfx, core.
file(GLOB RTR_PLAYGROUND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_playground STATIC ${RTR_PLAYGROUND_SOURCES})
target_link_libraries(rtr_playground PUBLIC rtr_vk rtr_shader rtr_gfx rtr_core)
