# engine/core: math on GLM, Image + OpenImageIO I/O, image metrics, Result/Error, logging.
file(GLOB RTR_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_core STATIC ${RTR_CORE_SOURCES})
target_include_directories(rtr_core PUBLIC ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtr_core PUBLIC glm::glm PRIVATE rtr_oiio)
