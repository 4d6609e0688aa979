#pragma once

// Private to perception/: CELLGUARD_VECTOR_CLONES before a function that the compiler
// vectorises builds it twice, for AVX2 and for the x86-64 baseline (SSE2), and the program picks
// one when it loads (GCC's function multi-versioning). The clones compute the same results:
// integer operations, or float operations without contraction, in the same order. Elsewhere
// (other compilers, other CPUs) the function is built once.

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define CELLGUARD_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define CELLGUARD_VECTOR_CLONES
#endif
