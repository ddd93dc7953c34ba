list(APPEND SF_CORE_SOURCES
  lines/chain_paths.cpp
  lines/continuous_visibility.cpp
  lines/feature_edges.cpp
  lines/id_raster.cpp
  lines/line_cache.cpp
  lines/line_paths.cpp
  lines/mesh_defects.cpp
  lines/path_matching.cpp
  lines/priority.cpp
  lines/screen_samples.cpp
  lines/silhouettes.cpp
  lines/stroke_raster.cpp
  lines/temporal_visibility.cpp
  lines/visibility.cpp
)
# The priority buffer's pixel test and the degree of visibility's window are written without
# branches; without trapping maths the compiler vectorises them (as colour/sources.cmake says of
# the composite kernels).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/id_raster.cpp ${CMAKE_CURRENT_LIST_DIR}/visibility.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
