cmake_minimum_required(VERSION 3.22)
project(depict VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Expressive rendering and style acquisition")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (python/) is a shared object that links the static library into itself.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DEPICT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DEPICT_BUILD_BENCH "Build the Google Benchmark programs" OFF)
option(DEPICT_BUILD_VIEWER "Build the studio (depict studio, alias depict-view; GLFW + Dear ImGui)" ON)
option(DEPICT_BUILD_PYTHON "Build the depict Python package (pybind11, numpy)" ON)
option(DEPICT_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(DEPICT_WERROR "Treat warnings as errors (on in CI)" OFF)
option(DEPICT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer"
       OFF)

# The sanitizer build (`make sanitize`, run by CI): every target, the library included, so a
# report points into depict's code; undefined behaviour stops the program (no recovery).
if(DEPICT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The instrumentation makes GCC 12 report -Wmaybe-uninitialized inside libstdc++
  # (std::function in <regex>) where nothing is uninitialised: not an error of ours.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# One place for warning flags (pbrt's pbrt_warnings).
add_library(depict_warnings INTERFACE)
target_compile_options(depict_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${DEPICT_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict on ordinary std::string concatenation at -O2 (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(depict_warnings INTERFACE -Wno-restrict)
endif()

find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(OpenEXR REQUIRED)  # render --passes: multi-layer EXR (image/exr.h)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
# The studio: Dear ImGui from Debian (libimgui-dev 1.86, with its GLFW and OpenGL 3 backends).
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)

include(EmbedFiles)

add_subdirectory(src/depict)
add_subdirectory(apps/depict)
if(DEPICT_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(DEPICT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEPICT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEPICT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
