#pragma once
// PEDI_HOT_CLONES: a hot function is also compiled for x86-64-v3 (AVX2, FMA) and picked at load
// time (GCC function multiversioning), so a default build runs on any x86-64 and still gets the
// wider vectors where the CPU has them. Builds that already target AVX2 (PEDI_NATIVE), other
// compilers and sanitizer builds get a plain function (the clones' ifunc resolvers run during
// relocation, before a sanitizer's runtime is up: an instrumented resolver crashes the
// program at load). Internal to the library.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__AVX2__) && !defined(__clang__) && \
    !defined(__SANITIZE_THREAD__) && !defined(__SANITIZE_ADDRESS__)
#define PEDI_HOT_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define PEDI_HOT_CLONES
#endif
