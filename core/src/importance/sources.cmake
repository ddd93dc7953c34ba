list(APPEND SF_CORE_SOURCES
  importance/gradients.cpp
  importance/importance_spec.cpp
  importance/map_io.cpp
  importance/refine.cpp
  importance/saliency.cpp
)
