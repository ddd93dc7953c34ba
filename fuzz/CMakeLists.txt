# libFuzzer harnesses (SF_FUZZ=ON, clang only; `make fuzz` builds them in build-fuzz/ and runs
# each for FUZZ_SECONDS). sf_core is compiled with coverage instrumentation and ASan+UBSan; each
# harness links libFuzzer's main. The same sources also build, without libFuzzer, into the replay
# tests of the ordinary build (tests/fuzz/tests.cmake).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SF_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

include(${PROJECT_SOURCE_DIR}/cmake/fuzz-harnesses.cmake)  # SF_FUZZ_HARNESSES

set(SF_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# -Wno-unknown-warning-option: cmake/warnings.cmake carries two GCC-only flags.
target_compile_options(sf_core PRIVATE -fsanitize=fuzzer-no-link ${SF_FUZZ_SAN} -Wno-unknown-warning-option)
target_link_options(sf_core INTERFACE ${SF_FUZZ_SAN})

foreach(h ${SF_FUZZ_HARNESSES})
  add_executable(${h} ${h}.cpp)
  target_link_libraries(${h} PRIVATE sf::core sf::warnings)
  target_compile_options(${h} PRIVATE -fsanitize=fuzzer ${SF_FUZZ_SAN} -Wno-unknown-warning-option)
  target_link_options(${h} PRIVATE -fsanitize=fuzzer ${SF_FUZZ_SAN})
endforeach()
add_custom_target(fuzzers DEPENDS ${SF_FUZZ_HARNESSES})
