# engine/shader: glslang wrapper (GLSL -> SPIR-V + log), includes, reflection.
file(GLOB RTR_SHADER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_shader STATIC ${RTR_SHADER_SOURCES})
target_link_libraries(rtr_shader PUBLIC rtr_core PRIVATE rtr_glslang)
