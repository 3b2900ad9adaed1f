#pragma once
// GCSPH_UNROLL: full unrolling of the short fixed-count loops over tensor components
// (CorrectionSums, the 6x6 algebra). On the GPU nvcc's `unroll`; on the host GCC's
// `GCC unroll` (without it GCC keeps the 10- and 15-entry moment loops rolled, with table
// lookups and runtime component indexing, which made the CPU correction pass ~28x a
// gradient pass) or clang's `unroll`.
// nvcc's front end does not know `GCC unroll` (warning 1675) but passes it on to the host
// compiler, which honours it; the warning is silenced, not the pragma.
#if defined(__CUDACC__) && !defined(__CUDA_ARCH__)
#pragma nv_diag_suppress 1675
#endif
#if defined(__CUDA_ARCH__)
#define GCSPH_UNROLL _Pragma("unroll")
#elif defined(__clang__)
#define GCSPH_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define GCSPH_UNROLL _Pragma("GCC unroll 16")
#else
#define GCSPH_UNROLL
#endif
