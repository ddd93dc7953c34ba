list(APPEND SF_BENCH_SOURCES render_bench.cpp)
list(APPEND SF_BENCH_LIBS sf::gl)
