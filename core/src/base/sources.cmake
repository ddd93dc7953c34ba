list(APPEND SF_CORE_SOURCES
  base/allocator.cpp
  base/atomic_file.cpp
  base/input_file.cpp
  base/json_input.cpp
  base/library_quiet.cpp
  base/params.cpp
  base/params_doc.cpp
  base/paths.cpp
  base/srgb.cpp
  base/frame_memory.cpp
  base/thread_priority.cpp
  base/strings.cpp
)
