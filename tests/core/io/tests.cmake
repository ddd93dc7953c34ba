sf_add_test(NAME test_core_io LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/scene_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/pfm_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_file_hostile_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_set_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_convert_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/view_text_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svg_lines_test.cpp)
