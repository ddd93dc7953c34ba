# The stylized-focus frame (Cole et al. 2006, §3), written once against a backend: the CPU
# backend lives here too; the GL one in gl/.
list(APPEND SF_CORE_SOURCES
  frame/backend.cpp
  frame/backend_cpu.cpp
  frame/frame_setup.cpp
  frame/line_passes.cpp
  frame/lines_over_colour.cpp
  frame/memory_estimate.cpp
  frame/params_reference.cpp
  frame/renderer.cpp
)
