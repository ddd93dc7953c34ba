# Tests mirror core/ and gl/. Each module lists its test sources in <dir>/tests.cmake by calling
# sf_add_test(NAME <exe> SOURCES ... LABELS cpu|gl [LIBS ...]). Every GoogleTest case becomes its
# own ctest entry (discovered when ctest runs, so the build does not need a GL context).
include(GoogleTest)

set(SF_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared assets folder (optional)")

add_library(sf_test_support STATIC support/test_support.cpp)
target_include_directories(sf_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(sf_test_support PUBLIC sf::core GTest::gtest PRIVATE sf::warnings)
target_compile_definitions(sf_test_support PRIVATE
  SF_TEST_SHARED_DIR="${SF_SHARED_DIR}"
  SF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SF_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

function(sf_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE sf_test_support GTest::gtest_main ${T_LIBS} sf::warnings)
  gtest_discover_tests(${T_NAME}
    DISCOVERY_MODE PRE_TEST
    # Names without the parameter's printed value (a struct prints as its raw bytes): stable
    # from run to run, so `ctest -R` and `--rerun-failed` work; the suites name their cases.
    NO_PRETTY_VALUES
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "STYLEFOCUS_CACHE=${CMAKE_BINARY_DIR}/test-cache")
endfunction()

foreach(dir core/base core/scene core/focus core/style core/colour core/io core/importance
            core/compose core/lines core/frame core/eval core/anim core/studio gl gl_lines cli studio fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/tests.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${dir}/tests.cmake)
  endif()
endforeach()

# Tools the test scripts use (scripts/compare-frames.sh).
add_executable(sf_image_diff tools/image_diff.cpp)
target_link_libraries(sf_image_diff PRIVATE ${OpenCV_LIBS} sf::warnings)
target_include_directories(sf_image_diff SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
