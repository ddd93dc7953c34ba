# The Cole colour pass (Cole et al. 2006, §3.2): geometry into a visibility buffer, shading,
# the blur pyramid, the composite, and their full-resolution reference.
list(APPEND SF_CORE_SOURCES
  colour/blur_levels.cpp
  colour/colour_composite.cpp
  colour/colour_effects.cpp
  colour/composite_blur.cpp
  colour/composite_downsample.cpp
  colour/composite_fxaa.cpp
  colour/composite_levels.cpp
  colour/composite_paper.cpp
  colour/composite_pixel.cpp
  colour/lighting.cpp
  colour/paper.cpp
  colour/shade_layers.cpp
  colour/shading_normals.cpp
  colour/texture_pyramid.cpp
  colour/triangle_raster.cpp
)
# The composite kernels' per-pixel loops select between float results (clamps, guarded
# divisions, minima and maxima): without trapping maths the compiler if-converts and vectorises
# them (no code here reads FP exceptions); GCC's default cost model at -O2 would leave most of
# them scalar. The paper grain (integer lerps) and the orchestration (ColourComposite) need
# neither.
set_source_files_properties(
  ${CMAKE_CURRENT_LIST_DIR}/composite_blur.cpp
  ${CMAKE_CURRENT_LIST_DIR}/composite_downsample.cpp
  ${CMAKE_CURRENT_LIST_DIR}/composite_fxaa.cpp
  ${CMAKE_CURRENT_LIST_DIR}/composite_levels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/composite_pixel.cpp
  PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
