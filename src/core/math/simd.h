/*
 * simd.h - loops built twice by GCC, for AVX2 and for baseline x86-64
 * (SSE2), one picked when the program loads (target_clones, over glibc's
 * ifunc): the per-pixel views' inner loops, written so the compiler can
 * make them SIMD.  The same operations either way, in wider lanes; IEEE
 * arithmetic rounds in a lane as it does alone, so the results are the
 * same bits.  Elsewhere (mingw, clang, the browser) the one build.
 */
#ifndef SHADING_SIMD_H
#define SHADING_SIMD_H

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define SL_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SL_SIMD_CLONES
#endif

/* A stage of such a loop, inlined into each build of its caller: called,
 * it would run in the baseline build only. */
#if defined(__GNUC__)
#define SL_SIMD_STAGE static inline __attribute__((always_inline))
#else
#define SL_SIMD_STAGE static inline
#endif

#endif
