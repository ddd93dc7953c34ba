list(APPEND SF_BENCH_SOURCES lines_bench.cpp)
list(APPEND SF_BENCH_SOURCES lines_gl_bench.cpp)
