# The line passes on both backends, and the GL backend's against the CPU's (label gl).
if(SF_WITH_GL)
  sf_add_test(NAME test_gl_lines LABELS gl LIBS sf::gl SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/../gl/gl_fixture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/gl_lines_test.cpp)
endif()
