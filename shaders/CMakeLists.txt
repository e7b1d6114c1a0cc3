# Built-in shaders: every shaders/<name>.<stage>.glsl is compiled to SPIR-V at build time into the build
# folder (glslangValidator with a depfile, so edits to included lib/ files rebuild), and embedded in the
# library rtr_builtin_shaders together with the text of lib/*.glsl and effects/*.json (so runtime-compiled
# effects can #include the shading library and the binary needs no source tree).
set(RTR_SPV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spv)
file(MAKE_DIRECTORY ${RTR_SPV_DIR})

file(GLOB RTR_GLSL CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
file(GLOB RTR_TEXT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.glsl ${CMAKE_CURRENT_SOURCE_DIR}/effects/*.json)

set(generated_headers "")
set(spirv_entries "")
set(text_entries "")
set(includes "")
foreach(src ${RTR_GLSL})
  get_filename_component(file ${src} NAME)                # lit.vert.glsl
  string(REGEX MATCH "^([A-Za-z0-9_-]+)\\.(vert|frag|geom|comp|tesc|tese)\\.glsl$" ok ${file})
  if(NOT ok)
    message(FATAL_ERROR "shaders/${file}: name must be <name>.<stage>.glsl")
  endif()
  set(stage ${CMAKE_MATCH_2})
  string(MAKE_C_IDENTIFIER "rtr_spv_${file}" var)
  set(out ${RTR_SPV_DIR}/${file}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -S ${stage} -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn ${var} --depfile ${out}.d -o ${out} ${src}
    DEPENDS ${src}
    DEPFILE ${out}.d
    COMMENT "glslang ${file}"
    VERBATIM)
  list(APPEND generated_headers ${out})
  string(APPEND includes "#include \"${file}.h\"\n")
  string(APPEND spirv_entries "    {\"${file}\", {${var}, std::size(${var})}},\n")
endforeach()

foreach(src ${RTR_TEXT})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src}) # lib/shading.glsl
  string(MAKE_C_IDENTIFIER "rtr_text_${rel}" var)
  set(out ${RTR_SPV_DIR}/${var}.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${src} -DOUT=${out} -DVAR=${var} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${src} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "embed ${rel}"
    VERBATIM)
  list(APPEND generated_headers ${out})
  string(APPEND includes "#include \"${var}.h\"\n")
  string(APPEND text_entries "    {\"${rel}\", ${var}},\n")
endforeach()

configure_file(${CMAKE_CURRENT_SOURCE_DIR}/builtin_registry.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_registry.cpp @ONLY)

add_library(rtr_builtin_shaders STATIC ${CMAKE_CURRENT_BINARY_DIR}/builtin_registry.cpp ${generated_headers})
target_include_directories(rtr_builtin_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${RTR_SPV_DIR})
