# engine/render: Renderer facade over the backends; built-in effects.
file(GLOB RTR_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_render STATIC ${RTR_RENDER_SOURCES})
target_link_libraries(rtr_render PUBLIC rtr_scene PRIVATE rtr_vk rtr_reference rtr_builtin_shaders)
