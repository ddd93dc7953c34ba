sf_add_test(NAME test_core_lines LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/chain_paths_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/feature_edges_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/silhouettes_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/priority_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/screen_samples_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_matching_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/visibility_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/continuous_visibility_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/id_raster_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stroke_raster_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/density_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/line_cache_test.cpp)
