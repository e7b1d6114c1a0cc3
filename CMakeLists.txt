cmake_minimum_required(VERSION 3.25)
project(rtr VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# -Wno-restrict: GCC 12 false positive in std::string concatenation (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Wno-restrict)

# Debian packages, found once (third_party/ holds only this glue).
include(third_party/dependencies.cmake)

enable_testing()

# Engine layers, bottom first; each folder is its own target and links only downward.
add_subdirectory(shaders)
add_subdirectory(engine/core)
add_subdirectory(engine/gfx)
add_subdirectory(engine/reference)
add_subdirectory(engine/shader)
add_subdirectory(engine/scene)
add_subdirectory(engine/vk)
add_subdirectory(engine/render)
add_subdirectory(engine/playground)
add_subdirectory(engine/platform)
add_subdirectory(engine/app)
add_subdirectory(tools)
add_subdirectory(tests)
