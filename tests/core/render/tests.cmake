sf_add_test(NAME test_core_render LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/texture_pyramid_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangle_raster_test.cpp)
