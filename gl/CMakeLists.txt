# sf::gl — the OpenGL 4.5 renderer; depends on sf::core only. Shaders are real files in
# shaders/, embedded into the library at build time.
include(${CMAKE_CURRENT_SOURCE_DIR}/sources.cmake)
