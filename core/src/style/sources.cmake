list(APPEND SF_CORE_SOURCES
  style/style.cpp
  style/palette.cpp
  style/line_textures.cpp
)
