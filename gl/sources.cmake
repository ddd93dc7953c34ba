add_library(sf_gl STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/context.cpp
)
add_library(sf::gl ALIAS sf_gl)
target_include_directories(sf_gl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sf_gl PUBLIC sf::core PkgConfig::EPOXY PRIVATE OpenGL::EGL sf::warnings)
