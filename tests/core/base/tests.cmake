sf_add_test(NAME test_core_base LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/params_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/strings_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/hostile_params_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/atomic_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_file_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/thread_priority_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_memory_test.cpp)
