#pragma once
// PEDI_HOT_CLONES: a hot function is also compiled for x86-64-v3 (AVX2, FMA) and picked at load
// time (GCC function multiversioning), so a default build runs on any x86-64 and still gets the
// wider vectors where the CPU has them. Builds that already target AVX2 (PEDI_NATIVE) and other
// compilers get a plain function. Internal to the library.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__) && !defined(__clang__)
#define PEDI_HOT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define PEDI_HOT_CLONES
#endif
