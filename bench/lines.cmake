list(APPEND SF_BENCH_SOURCES lines_bench.cpp)
