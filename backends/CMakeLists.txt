# sf::backends — the one place a frame backend is chosen (sf/backends/open_backend.h): with the GL
# backend of gl/ when SF_WITH_GL is on, the CPU backend of core alone otherwise.
if(SF_WITH_GL)
  set(SF_OPEN_BACKEND src/open_backend_gl.cpp)
else()
  set(SF_OPEN_BACKEND src/open_backend_cpu.cpp)
endif()
add_library(sf_backends STATIC src/choice.cpp ${SF_OPEN_BACKEND})
add_library(sf::backends ALIAS sf_backends)
target_include_directories(sf_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sf_backends PUBLIC sf::core PRIVATE sf::warnings)
if(SF_WITH_GL)
  target_link_libraries(sf_backends PRIVATE sf::gl)
endif()
