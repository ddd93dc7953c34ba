# The focus pull (issue 13): keyframes evaluated per frame, the frame loop with its look-back
# replay, shards, chunks and resume, sequences and their encoding.
list(APPEND SF_CORE_SOURCES
  anim/timeline.cpp
  anim/pull.cpp
  anim/pull_scene.cpp
  anim/coherence.cpp
)
