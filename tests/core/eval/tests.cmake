# Evidence that emphasis draws the eye (Cole et al. 2006, §4.1): the study's stimuli, fixation
# logs and E_f, the permutation test, the manifest and the analyses.
sf_add_test(NAME test_core_eval LABELS cpu SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/stimuli_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fixations_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/permutation_test_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/study_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scan_paths_test.cpp)
