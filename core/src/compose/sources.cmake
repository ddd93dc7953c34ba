list(APPEND SF_CORE_SOURCES
  compose/bilateral.cpp
  compose/compose.cpp
  compose/compose_job.cpp
  compose/levels.cpp
  compose/style_eval.cpp
  compose/styles.cpp
)
