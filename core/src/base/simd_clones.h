// SF_SIMD_CLONES: a hot loop's function compiled twice, for AVX2 and for the baseline x86-64,
// the one to run chosen once by the loader (GCC's target_clones). AVX2 without FMA: each lane
// does the baseline's operations in the same order, so the two give the same floats, bit for
// bit. Templates are inlined into cloned non-template wrappers (Clang clones no templates).
// Internal to core/src.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(SF_NO_SIMD_CLONES) && (!defined(__clang__) || __clang_major__ >= 14)
#define SF_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SF_SIMD_CLONES
#endif
