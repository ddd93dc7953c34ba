sf_add_test(NAME test_core_colour LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/colour_composite_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shade_layers_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/shading_normals_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/texture_pyramid_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/triangle_raster_test.cpp)
