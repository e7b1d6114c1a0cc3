# engine/app: the application shell of the windows (rtr view, windowed rtr play): the camera and its input
# rules, the viewer's session, clock and panels, the playground's overlay widgets. Above platform, render
# and playground; only tools link it.
file(GLOB RTR_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(rtr_app STATIC ${RTR_APP_SOURCES})
target_link_libraries(rtr_app PUBLIC rtr_platform rtr_render rtr_playground rtr_scene rtr_core rtr_imgui glfw)
