set(SF_GL_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/common.glsl
  # The composite maths, shared with the CPU composites (common.glsl includes it).
  ${CMAKE_CURRENT_SOURCE_DIR}/../core/include/sf/colour/composite_math.h
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/emphasis.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/lighting.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/scene.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/scene_colour.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/fullscreen.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/downsample.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/blur.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/shaders/composite.frag
)
set(SF_GL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/context.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/shader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/gpu_scene.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/framebuffer.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/backend_gl.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/backend_gl_lines.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/software_gl.cpp
)
# The line renderer (item buffer, priority buffer, strokes) appends its own sources and shaders.
include(${CMAKE_CURRENT_SOURCE_DIR}/lines.cmake)

string(REPLACE ";" "|" SF_GL_SHADER_ARG "${SF_GL_SHADERS}")
set(SF_GL_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${SF_GL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${SF_GL_SHADER_ARG}" -DOUTPUT=${SF_GL_EMBEDDED}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SF_GL_SHADERS} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders" VERBATIM)

add_library(sf_gl STATIC ${SF_GL_SOURCES} ${SF_GL_EMBEDDED})
add_library(sf::gl ALIAS sf_gl)
target_compile_features(sf_gl PUBLIC cxx_std_20)
target_include_directories(sf_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sf_gl PUBLIC sf::core PkgConfig::EPOXY PRIVATE sf::warnings)
