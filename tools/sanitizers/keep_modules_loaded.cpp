// Linked into every executable of the sanitizer build only (RTR_SANITIZE, top CMakeLists.txt): dlclose
// does nothing, so no shared library is ever unloaded from a test or rtr process.
//
// Why: the Vulkan loader dlopens the driver (lavapipe) and the layers and dlcloses them in
// vkDestroyInstance; GLFW does the same with libvulkan and the X11 extension libraries in glfwTerminate.
// Memory such a library keeps in its own globals for the life of the process (lavapipe allocates
// 128 bytes once, under pthread_once, and never frees them) becomes unreachable when its globals are
// unmapped, so LeakSanitizer reported it as a leak at exit, with the allocating frame shown as
// "<unknown module>" that no suppression can name. With the libraries kept loaded that memory stays
// reachable and every frame keeps its library's name (so a real leak there could be suppressed by
// library, see lsan.supp). rtr itself never calls dlopen or dlclose.
// Limits: a library's own destructors run at exit instead of at dlclose; nothing in rtr relies on when.
extern "C" int dlclose(void*) {
  return 0;
}
