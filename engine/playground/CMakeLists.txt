# engine/playground: the shader playground's engine side (Shadertoy mode: preamble, uniforms, the Image
# pass on Vulkan, headless frames) and full-pipeline mode (effects through render::Renderer). Links only
# downward: render, scene, vk, shader, gfx, core (and the embedded shader library for effect includes).
file(GLOB RTR_PLAYGROUND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_playground STATIC ${RTR_PLAYGROUND_SOURCES})
target_link_libraries(rtr_playground PUBLIC rtr_render rtr_scene rtr_vk rtr_shader rtr_gfx rtr_core PRIVATE rtr_builtin_shaders)
