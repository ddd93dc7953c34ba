# The studio's engine (issue 14): the render worker, the viewport's setup and camera, image
# mode's compose job.
list(APPEND SF_CORE_SOURCES
  studio/engine_bands.cpp
  studio/engine_image_job.cpp
  studio/engine_image_preview.cpp
  studio/engine_model_loader.cpp
  studio/engine_render_worker.cpp
  studio/engine_view.cpp
  studio/engine_key_at_playhead.cpp
)
