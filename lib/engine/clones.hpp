// The per-step loops are compiled once per instruction set and the loader
// picks the widest the processor has (GCC's target_clones). Every clone
// gives the same IEEE result: no -ffast-math, no FMA contraction
// (-ffp-contract=off in the Makefile), and no loop reduces a sum out of
// order. CLONE=avx512f|avx2|default in make builds one of them only, so
// that bench/clones can check that each gives the same bytes.
#pragma once

#if defined(GR_ONLY_TARGET)
#define GR_STRINGIFY2(x) #x
#define GR_STRINGIFY(x) GR_STRINGIFY2(x)
#define GR_VECTOR_CLONES __attribute__((target(GR_STRINGIFY(GR_ONLY_TARGET))))
#elif defined(GR_NO_CLONES)
#define GR_VECTOR_CLONES
#else
#define GR_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
