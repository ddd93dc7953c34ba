list(APPEND SF_BENCH_SOURCES studio_bench.cpp)
