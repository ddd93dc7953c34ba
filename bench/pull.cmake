list(APPEND SF_BENCH_SOURCES pull_bench.cpp)
