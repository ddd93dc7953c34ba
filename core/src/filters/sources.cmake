list(APPEND SF_CORE_SOURCES
  filters/colour_effects.cpp
)
