list(APPEND SF_CORE_SOURCES
  render/lighting.cpp
  render/memory_estimate.cpp
  render/shade_layers.cpp
  render/texture_pyramid.cpp
  render/triangle_raster.cpp
)
