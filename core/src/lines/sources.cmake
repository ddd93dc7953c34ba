list(APPEND SF_CORE_SOURCES
  lines/chain_paths.cpp
  lines/continuous_visibility.cpp
  lines/feature_edges.cpp
  lines/id_raster.cpp
  lines/line_cache.cpp
  lines/line_paths.cpp
  lines/priority.cpp
  lines/screen_samples.cpp
  lines/silhouettes.cpp
  lines/stroke_raster.cpp
  lines/temporal_visibility.cpp
  lines/visibility.cpp
)
