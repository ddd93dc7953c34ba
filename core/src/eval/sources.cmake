# Evidence that emphasis draws the eye (Cole et al. 2006, §4.1): the study's stimuli, fixation
# logs and E_f, a stratified permutation test, and a saliency model as a proxy viewer.
list(APPEND SF_CORE_SOURCES
  eval/stimuli.cpp
  eval/fixations.cpp
  eval/permutation_test.cpp
  eval/proxy_viewer.cpp
  eval/study.cpp
  eval/study_render.cpp
  eval/scan_paths.cpp
)
