/* What the two compiled kernels (_fuzzy.c, _kmeans.c) share: eight frames at a time, the same
 * bits on every x86-64.
 *
 * One build for every x86-64: the hot loops are compiled for AVX-512, AVX2 and the baseline,
 * the widest the CPU has chosen when the module loads (the results are the same). -DHOT= builds
 * one code path, for checking that each gives the same bits.
 *
 * The compiler's vector type of eight doubles is one 512-bit register, two 256-bit or four
 * 128-bit ones, as the CPU has; its operations are elementwise, so their results do not depend
 * on which. */
#ifndef PAPER_LIB_SIMD_H
#define PAPER_LIB_SIMD_H

#include <string.h>

#if !defined(HOT) && defined(__GNUC__) && defined(__x86_64__) && defined(__linux__)
#define HOT __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#elif !defined(HOT)
#define HOT
#endif

#define LANES 8

typedef double v8 __attribute__((vector_size(LANES * sizeof(double))));
typedef long long lanes __attribute__((vector_size(LANES * sizeof(long long))));

static inline __attribute__((always_inline)) v8 load8(const double *p)
{
    v8 v;
    memcpy(&v, p, sizeof v);
    return v;
}

static inline __attribute__((always_inline)) void store8(double *p, v8 v) { memcpy(p, &v, sizeof v); }

/* The eight lanes' sum, combined pairwise in a fixed order. */
static inline __attribute__((always_inline)) double pairwise(v8 a)
{
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

/* Where the mask is set, b; elsewhere a. */
static inline __attribute__((always_inline)) v8 pick(v8 a, v8 b, lanes mask)
{
    return (v8)(((lanes)a & ~mask) | ((lanes)b & mask));
}

#endif
