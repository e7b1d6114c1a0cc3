# engine/gfx: API-neutral vocabulary (own enums, PipelineDesc, vertex layout). No Vulkan here.
file(GLOB RTR_GFX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_gfx STATIC ${RTR_GFX_SOURCES})
target_link_libraries(rtr_gfx PUBLIC rtr_core)
# shaders/lib/*.glsl is also C++ (gfx/shading.h).
target_include_directories(rtr_gfx PUBLIC ${PROJECT_SOURCE_DIR}/shaders)
