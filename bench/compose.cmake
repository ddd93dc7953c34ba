list(APPEND SF_BENCH_SOURCES compose_bench.cpp)
