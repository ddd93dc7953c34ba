# The stylized-focus frame (Cole et al. 2006, §3): written once against a backend.
list(APPEND SF_CORE_SOURCES
  frame/frame_setup.cpp
  frame/memory_estimate.cpp
  frame/params_reference.cpp
)
