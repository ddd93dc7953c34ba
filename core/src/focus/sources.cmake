list(APPEND SF_CORE_SOURCES
  focus/focus.cpp
)
