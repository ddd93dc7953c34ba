list(APPEND SF_CORE_SOURCES
  scene/camera.cpp
  scene/load_model.cpp
  scene/assimp_import.cpp
  scene/import_isolated.cpp
  scene/scene_textures.cpp
  scene/model_precheck.cpp
  scene/model_references.cpp
  scene/precheck_collada.cpp
  scene/precheck_gltf.cpp
  scene/precheck_off.cpp
  scene/precheck_ply.cpp
  scene/precheck_stl.cpp
  scene/scene_cache.cpp
  scene/primitives.cpp
  scene/scene.cpp
  scene/up_axis_inference.cpp
)
