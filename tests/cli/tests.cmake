add_test(NAME cli.BadInputIsOneClearErrorAndNoOutput
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/bad_input.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/test-output/cli_bad_input)
set_tests_properties(cli.BadInputIsOneClearErrorAndNoOutput PROPERTIES LABELS "gl;cli"
  ENVIRONMENT "STYLEFOCUS_CACHE=off" TIMEOUT 1200)
add_test(NAME cli.ParamsListsEveryKey COMMAND $<TARGET_FILE:stylefocus> params --markdown)
set_tests_properties(cli.ParamsListsEveryKey PROPERTIES LABELS "cpu;cli"
  PASS_REGULAR_EXPRESSION "desaturation.at_lo.*paper.scale")
# docs/params.md is generated: fail when it drifts from the one declaration table.
add_test(NAME cli.ParamsDocIsCurrent
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-params-doc.sh $<TARGET_FILE:stylefocus>
          ${PROJECT_SOURCE_DIR}/docs/params.md)
set_tests_properties(cli.ParamsDocIsCurrent PROPERTIES LABELS "cpu;cli")
# ... and that check can fail: a copy with one line edited by hand is refused.
add_test(NAME cli.ParamsDocCheckCatchesHandEdits
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/params_doc_edit.sh $<TARGET_FILE:stylefocus>
          ${PROJECT_SOURCE_DIR}/docs/params.md ${CMAKE_BINARY_DIR}/test-output/cli_params_doc)
set_tests_properties(cli.ParamsDocCheckCatchesHandEdits PROPERTIES LABELS "cpu;cli")
add_test(NAME cli.LayersSvgAndEmphasisOutputs
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/layers_svg.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_BINARY_DIR}/test-output/cli_layers)
set_tests_properties(cli.LayersSvgAndEmphasisOutputs PROPERTIES LABELS "gl;cli")
# The SVG a designer can use (issue 11): a path per run, drawn by librsvg as lines.png is.
add_test(NAME cli.LinesSvgMatchesLinesLayer
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/lines_svg.sh $<TARGET_FILE:stylefocus> $<TARGET_FILE:sf_image_diff>
          ${CMAKE_BINARY_DIR}/test-output/cli_lines_svg)
set_tests_properties(cli.LinesSvgMatchesLinesLayer PROPERTIES LABELS "cpu;cli" SKIP_RETURN_CODE 77)
# The set-up guard: every system file the build uses comes from a package install-deps.sh installs.
add_test(NAME setup.InstallDepsCoversEverythingTheBuildUses
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-deps.sh ${CMAKE_BINARY_DIR})
set_tests_properties(setup.InstallDepsCoversEverythingTheBuildUses PROPERTIES LABELS "cpu;setup" SKIP_RETURN_CODE 77)
# Nothing changed in the pictures: the small scenes against the goldens drawn before the frame
# moved out of gl/ (tests/cli/golden_cases.sh), on each backend.
add_test(NAME cli.FramesMatchTheirGoldens
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/golden_frames.sh $<TARGET_FILE:stylefocus> $<TARGET_FILE:sf_image_diff>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/test-output/golden_frames)
set_tests_properties(cli.FramesMatchTheirGoldens PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
# The build without GL (make test builds it in build-nogl/): render and compose on the CPU alone,
# the default scene byte for byte as the full build's CPU backend draws it.
set(SF_NOGL_BUILD_DIR "" CACHE PATH "A build configured with SF_WITH_GL=OFF, checked against this one")
add_test(NAME cli.BuildWithoutGlRendersTheSameImage
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/no_gl_build.sh $<TARGET_FILE:stylefocus> "${SF_NOGL_BUILD_DIR}"
          ${CMAKE_BINARY_DIR}/test-output/no_gl_build)
set_tests_properties(cli.BuildWithoutGlRendersTheSameImage PROPERTIES LABELS "cpu;cli" SKIP_RETURN_CODE 77
  ENVIRONMENT "STYLEFOCUS_CACHE=off")
# Issue 11 item 8: a 2D focus off the model is what the user asked for, but render says so and
# where the nearest surface point is (the default scene, focus at the image's left edge).
add_test(NAME cli.FocusOffTheModelIsReported
  COMMAND $<TARGET_FILE:stylefocus> render --backend cpu --size 320x180 --focus 2d:0.01,0.5
          -o ${CMAKE_BINARY_DIR}/test-output/focus_off_model.png)
set_tests_properties(cli.FocusOffTheModelIsReported PROPERTIES LABELS "cpu;cli"
  PASS_REGULAR_EXPRESSION "warning: the 2D focus 2d:0.01,0.5 lies off the model; its nearest surface point is [0-9]+ px away, at pixel [0-9]+,[0-9]+ .*--focus-at-pixel")
# A missing .mtl is one warning line, and the model still renders (with the palette).
add_test(NAME cli.MissingMtlIsOneWarning
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/missing_mtl.sh $<TARGET_FILE:stylefocus> ${CMAKE_BINARY_DIR}/test-output/cli_missing_mtl)
set_tests_properties(cli.MissingMtlIsOneWarning PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
# A model stood up by inference says so once on stderr; info says how and how to override.
add_test(NAME cli.UpAxisInferredIsNotedOnce
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/up_axis_note.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_BINARY_DIR}/test-output/cli_up_axis)
set_tests_properties(cli.UpAxisInferredIsNotedOnce PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
# Issue 13: the stylized focus pull on the house (small, CPU backend): MP4 and PNG/SVG sequences,
# a frame alone equal to the sequential run's, bad keyframes; shards (the GNU parallel recipe),
# chunks, the Slurm array script, encode, and a killed run resumed.
add_test(NAME cli.PullSequencesAndVideo
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/pull_sequences.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_BINARY_DIR}/test-output/cli_pull)
set_tests_properties(cli.PullSequencesAndVideo PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
add_test(NAME cli.PullShardsChunksResumeAndSlurm
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/pull_farm.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/scripts/slurm-pull.sbatch
          ${CMAKE_BINARY_DIR}/test-output/cli_pull_farm)
set_tests_properties(cli.PullShardsChunksResumeAndSlurm PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
# Issue 13, point 1 on the shared models: 120-frame pulls across Fallingwater and the city to MP4
# and PNGs, ffprobe'd, and a middle frame alone equal to the sequential run's (skips without ../shared).
add_test(NAME cli.PullOfSharedModels
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/pull_shared_models.sh $<TARGET_FILE:stylefocus>
          ${SF_SHARED_DIR}/assets/models ${CMAKE_BINARY_DIR}/test-output/cli_pull_shared)
set_tests_properties(cli.PullOfSharedModels PROPERTIES LABELS "cpu;cli" SKIP_RETURN_CODE 77 ENVIRONMENT "STYLEFOCUS_CACHE=off")
# The study of Cole et al. 2006, §4.1: stimuli, manifest, fixation log, E_f against the controls.
add_test(NAME cli.StudyAndEvaluateFindTheEmphasis
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/study_evaluate.sh $<TARGET_FILE:stylefocus>
          ${CMAKE_BINARY_DIR}/test-output/cli_study)
set_tests_properties(cli.StudyAndEvaluateFindTheEmphasis PROPERTIES LABELS "cpu;cli" ENVIRONMENT "STYLEFOCUS_CACHE=off")
