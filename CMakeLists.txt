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

# RTR_SANITIZE=ON: everything (engine, rtr CLI, tests) with AddressSanitizer (LeakSanitizer included)
# and UndefinedBehaviorSanitizer, in its own build folder (tools/dev.sh test --sanitize uses build-asan).
# -O1 -g rather than Release's -O2: the ASan documentation's recommendation, it compiles faster (the whole
# tree is rebuilt from scratch in CI), keeps stacks complete enough to read (few inlined frames) and costs
# little run time, which is spent mostly in lavapipe and the validation layer (not instrumented).
# Assertions stay on (no NDEBUG): a failed assert is as much a bug as a sanitizer report.
# -fno-sanitize-recover=all: the first UB report ends the process with an error, so its test fails.
# The run-time options (halt on error, leak detection, suppressions) are set per test in tests/.
option(RTR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(RTR_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RTR_SANITIZE needs GCC or Clang")
  endif()
  set(RTR_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${RTR_SANITIZE_FLAGS} -O1 -g)
  add_link_options(${RTR_SANITIZE_FLAGS})
  # tools/sanitizers/keep_modules_loaded.cpp (why there) goes into every executable. Compiled here, at
  # configure time, so that add_link_options can name it without a target every executable depends on.
  set(keep_src ${PROJECT_SOURCE_DIR}/tools/sanitizers/keep_modules_loaded.cpp)
  set(keep_obj ${CMAKE_BINARY_DIR}/keep_modules_loaded.o)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${keep_src})
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -c -O1 -fPIC ${keep_src} -o ${keep_obj} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cannot compile ${keep_src}")
  endif()
  add_link_options("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:${keep_obj}>")
  foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
    string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
  endforeach()
endif()

# libFuzzer harnesses (tests/fuzz, docs/reliability.md): the whole tree gets coverage instrumentation and
# ASan + UBSan, the harnesses link libFuzzer. Its own build folder (tools/fuzz.sh uses build-fuzz).
option(RTR_FUZZ "Build the libFuzzer harnesses with -fsanitize=fuzzer,address,undefined (needs clang)" OFF)
if(RTR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RTR_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
endif()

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
