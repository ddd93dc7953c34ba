sf_add_test(NAME test_core_compose LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/levels_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/styles_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lines_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tiny_images_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/compose_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/chroma_test.cpp)
if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/video_test.cpp)
  sf_add_test(NAME test_core_video LABELS cpu SOURCES ${CMAKE_CURRENT_LIST_DIR}/video_test.cpp
    ${CMAKE_CURRENT_LIST_DIR}/temporal_test.cpp ${CMAKE_CURRENT_LIST_DIR}/frame_reader_test.cpp)
endif()
