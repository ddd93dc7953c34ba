list(APPEND SF_CORE_SOURCES
  base/allocator.cpp
  base/atomic_file.cpp
  base/params.cpp
  base/paths.cpp
  base/srgb.cpp
  base/strings.cpp
)
