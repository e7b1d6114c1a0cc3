# engine/scene: scene and effect files (JSON), glTF import (tinygltf), procedural meshes.
file(GLOB RTR_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_scene STATIC ${RTR_SCENE_SOURCES})
target_link_libraries(rtr_scene PUBLIC rtr_gfx PRIVATE nlohmann_json::nlohmann_json rtr_tinygltf rtr_oiio)
