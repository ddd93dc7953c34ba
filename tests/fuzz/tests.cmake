# Replay tests of the fuzz harnesses: each fuzz/<harness>.cpp is built without libFuzzer, with
# fuzz/replay_main.cpp, and run over the crashes kept in tests/data/fuzz/<harness>/ (regression
# inputs, minimised) and the seed corpus fuzz/seeds/<harness>/. A crash, sanitizer report or
# violated property fails the test.
include(${PROJECT_SOURCE_DIR}/cmake/fuzz-harnesses.cmake)
foreach(h ${SF_FUZZ_HARNESSES})
  add_executable(${h}_replay ${PROJECT_SOURCE_DIR}/fuzz/${h}.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(${h}_replay PRIVATE sf::core sf::warnings)
  add_test(NAME fuzz.${h}.replay
    COMMAND ${h}_replay --verbose ${CMAKE_CURRENT_SOURCE_DIR}/data/fuzz/${h} ${PROJECT_SOURCE_DIR}/fuzz/seeds/${h})
  set_tests_properties(fuzz.${h}.replay PROPERTIES LABELS "cpu;fuzz" TIMEOUT 300
    ENVIRONMENT "STYLEFOCUS_CACHE=${CMAKE_BINARY_DIR}/test-cache")
endforeach()
