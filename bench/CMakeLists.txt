# One benchmark executable, `sf_bench`, that prints a table and writes out/bench.json.
# Each area lists its cases in bench/<area>.cmake (appending to SF_BENCH_SOURCES).
# The frame cases draw through sf::backends (the GL backend where the build has one).
set(SF_BENCH_SOURCES bench_main.cpp bench_support.cpp frame_bench.cpp)
foreach(area scene render lines compose pull studio)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake)
  endif()
endforeach()
add_executable(sf_bench ${SF_BENCH_SOURCES})
target_include_directories(sf_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sf_bench PRIVATE sf::core sf::backends sf::warnings ${SF_BENCH_LIBS})
target_compile_definitions(sf_bench PRIVATE SF_BENCH_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
