# engine/vk: device selection, owners, memory, upload/readback, PipelineDesc -> VkPipeline, cache.
file(GLOB RTR_VK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_vk STATIC ${RTR_VK_SOURCES})
target_link_libraries(rtr_vk PUBLIC rtr_gfx rtr_shader Vulkan::Vulkan)
