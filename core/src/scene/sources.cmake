list(APPEND SF_CORE_SOURCES
  scene/camera.cpp
  scene/load_model.cpp
  scene/scene_cache.cpp
  scene/primitives.cpp
  scene/scene.cpp
)
