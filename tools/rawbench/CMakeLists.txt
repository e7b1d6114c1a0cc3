# The raw-Vulkan spheres-N program (/work/shared/bench/spheres.md) that `rtr bench --compare-raw` times
# against the engine. Links only Vulkan and glm: no engine code, so the comparison has no shared cost.

# Shaders are compiled at build time into C headers (uint32_t arrays) in the build dir only.
set(RAWBENCH_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(RAWBENCH_SHADER_HEADERS)

# rawbench_shader(<stage> <source> <variable> <header name> [glslang args...])
function(rawbench_shader stage source variable header)
  set(out ${RAWBENCH_GENERATED_DIR}/rawbench/${header})
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RAWBENCH_GENERATED_DIR}/rawbench
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -S ${stage} ${ARGN} --vn ${variable} -o ${out}
            ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    COMMENT "glslangValidator ${source} -> ${header}"
    VERBATIM)
  set(RAWBENCH_SHADER_HEADERS ${RAWBENCH_SHADER_HEADERS} ${out} PARENT_SCOPE)
endfunction()

rawbench_shader(vert spheres.vert.glsl kRawSpheresVertInstanced spheres_vert_instanced.spv.h -DINSTANCED=1)
rawbench_shader(vert spheres.vert.glsl kRawSpheresVertDraws spheres_vert_draws.spv.h)
rawbench_shader(frag spheres.frag.glsl kRawSpheresFrag spheres_frag.spv.h)

add_library(rtr_rawbench STATIC
  raw_context.cpp
  raw_pipeline.cpp
  raw_resources.cpp
  raw_spheres.cpp
  spheres_scene.cpp
  vk_check.cpp
  ${RAWBENCH_SHADER_HEADERS})
target_include_directories(rtr_rawbench
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..        # #include "rawbench/raw_spheres.h"
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${RAWBENCH_GENERATED_DIR})
target_link_libraries(rtr_rawbench PUBLIC Vulkan::Vulkan glm::glm)

# One frame of each variant at 1x and 4x with validation (message counts, image statistics), an optional
# PPM dump, and the 60-frame timing table. Not a test: nothing here is timed by ctest.
add_executable(rtr_rawbench_check check_main.cpp)
target_link_libraries(rtr_rawbench_check PRIVATE rtr_rawbench)
set_target_properties(rtr_rawbench_check PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
