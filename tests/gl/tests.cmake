# The GL backend against the CPU one, and what both must show (label gl: needs a GL context).
if(SF_WITH_GL)
  sf_add_test(NAME test_gl_colour LABELS gl LIBS sf::gl SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/gl_fixture.cpp
    ${CMAKE_CURRENT_LIST_DIR}/emphasis_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/colour_effects_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/shared_models_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/composite_reference_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cpu_composite_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/cpu_geometry_test.cpp)
endif()
