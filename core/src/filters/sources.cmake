list(APPEND SF_CORE_SOURCES
  filters/colour_effects.cpp
  filters/blur_levels.cpp
  filters/colour_composite.cpp
)
# The composite's per-pixel loops select between float results (clamps, guarded divisions):
# without trapping maths the compiler if-converts and vectorises them (no code here reads FP
# exceptions); GCC's default cost model at -O2 would leave most of them scalar.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/colour_composite.cpp PROPERTIES COMPILE_OPTIONS
  "-fno-trapping-math;$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>")
