#pragma once
// One host-device qualifier for every particle kernel (AMReX_GpuQualifiers.H style).
// A kernel written once with GCSPH_HD compiles for the CPU (g++, or nvcc's host pass)
// and for the GPU (nvcc's device pass).

#if defined(__CUDACC__)
#define GCSPH_HD __host__ __device__
#define GCSPH_FORCEINLINE __forceinline__
#else
#define GCSPH_HD
#define GCSPH_FORCEINLINE inline __attribute__((always_inline))
#endif

// True inside the device pass of nvcc (code that only the GPU runs).
#if defined(__CUDA_ARCH__)
#define GCSPH_DEVICE_PASS 1
#else
#define GCSPH_DEVICE_PASS 0
#endif
