// SPDX-License-Identifier: GPL-3.0-or-later
// GLOSSA_LANES marks a function whose loops GCC is to vectorize for the processor it runs on: a
// clone for AVX2 (x86-64-v3), chosen at load time where the processor has it, and the baseline
// (SSE2) otherwise. The results must not depend on the clone, so a file that uses it is built
// with -ffp-contract=off (no fused multiply-adds, which AVX2 has and SSE2 has not; GCC contracts
// even under -std=c++20) and keeps its sums in explicit lanes added in a fixed order.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define GLOSSA_LANES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define GLOSSA_LANES
#endif
