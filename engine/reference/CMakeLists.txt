# engine/reference: the CPU reference pipeline. Depends on gfx (and core through it) only; never on vk/,
# shader/ or Vulkan headers, so it and its tests run with no Vulkan loader.
file(GLOB RTR_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_reference STATIC ${RTR_REFERENCE_SOURCES})
target_link_libraries(rtr_reference PUBLIC rtr_gfx)
# The reference follows lavapipe's float arithmetic operation by operation (interpolation.h, sampler.h):
# the compiler must not contract a * b + c into an FMA where lavapipe rounds twice (or the reverse).
target_compile_options(rtr_reference PRIVATE -ffp-contract=off)
