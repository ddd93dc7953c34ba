list(APPEND SF_BENCH_SOURCES render_bench.cpp)
