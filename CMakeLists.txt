cmake_minimum_required(VERSION 3.25)
project(posekit VERSION 0.1.0 LANGUAGES C CXX)

option(POSEKIT_BUILD_APP "Build the posekit command" ON)
option(POSEKIT_BUILD_TESTS "Build the tests" ON)
option(POSEKIT_BUILD_BENCH "Build the benchmarks" ON)
option(POSEKIT_BUILD_GL_TESTS "Build the OpenGL tests (OSMesa)" ON)
option(POSEKIT_WERROR "Treat warnings as errors in our own code" OFF)
option(POSEKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Warnings for our own targets only (linked PRIVATE), never for third-party code.
add_library(posekit_warnings INTERFACE)
target_compile_options(posekit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict falsely inside std::string's operator+ at -O2/-O3 (GCC bug 105329).
  target_compile_options(posekit_warnings INTERFACE -Wno-restrict)
endif()
if(POSEKIT_WERROR)
  target_compile_options(posekit_warnings INTERFACE -Werror)
endif()

if(POSEKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(core)
if(POSEKIT_BUILD_APP)
  add_subdirectory(app)
endif()
if(POSEKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POSEKIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
