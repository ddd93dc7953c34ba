# The fuzz harnesses, one per input surface: fuzz/<name>.cpp, seeds in fuzz/seeds/<name>/,
# crashes kept as regression inputs in tests/data/fuzz/<name>/. Used by fuzz/CMakeLists.txt
# (libFuzzer builds) and tests/fuzz/tests.cmake (replay tests); scripts/fuzz.sh reads the list
# from the build.
set(SF_FUZZ_HARNESSES
  fuzz_scene
  fuzz_style
  fuzz_set
  fuzz_focus
  fuzz_gradient
  fuzz_image
  fuzz_importance_map
  fuzz_model
  fuzz_study
  fuzz_fixations)
