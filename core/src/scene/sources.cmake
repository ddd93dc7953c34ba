list(APPEND SF_CORE_SOURCES
  scene/camera.cpp
  scene/primitives.cpp
  scene/scene.cpp
)
