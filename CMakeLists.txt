cmake_minimum_required(VERSION 3.25)
project(stylefocus VERSION 0.1.0 LANGUAGES C CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are refused: use `make build` or `cmake --preset dev`.")
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SF_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SF_BUILD_TESTS "Build the test suite" ON)
option(SF_BUILD_BENCH "Build the benchmarks" ON)
# Off: no gl/, no EGL, no epoxy — `stylefocus render` and `compose` on the CPU backend alone
# (make test builds this too: build-nogl/).
option(SF_WITH_GL "Build the OpenGL backend (gl/)" ON)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/warnings.cmake)
include(cmake/dependencies.cmake)
include(cmake/sanitize.cmake)  # SF_SANITIZE (make test-sanitize), SF_FUZZ (make fuzz)

add_subdirectory(core)
if(SF_FUZZ)  # the libFuzzer build (build-fuzz/) needs sf::core only
  add_subdirectory(fuzz)
else()
  if(SF_WITH_GL)
    add_subdirectory(gl)
  endif()
  add_subdirectory(backends)
  add_subdirectory(apps/cli)
  if(SF_WITH_GL)
    add_subdirectory(apps/studio)  # stylefocus-studio (issue 14): GLFW + Dear ImGui
  endif()
endif()

if(SF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SF_BUILD_BENCH)
  add_subdirectory(bench)
endif()
