#pragma once
// GCSPH_UNROLL: asks nvcc to unroll the next fixed-trip-count loop, so that the small
// local arrays of the per-particle algebra (SymTensor3, the 6x6 system of (11)) are indexed
// with compile-time constants and stay in registers instead of spilling to local memory.
// Only nvcc's device pass sees it: g++ (and nvcc's host pass, which hands the code to g++)
// unrolls such loops itself at -O2/-O3, and would warn about an unknown pragma.
#if defined(__CUDA_ARCH__)
#define GCSPH_UNROLL _Pragma("unroll")
#else
#define GCSPH_UNROLL
#endif
