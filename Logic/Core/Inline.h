#pragma once
/// TV_INLINE forces inlining of the small per-sample kernels (cell, interpolation, table
/// lookup, shading, compositing). In the large ray loops, instantiated for four voxel types,
/// GCC's heuristics otherwise leave them as calls that spill the loop's state every sample.
#if defined(__GNUC__) || defined(__clang__)
#define TV_INLINE inline __attribute__((always_inline))
#define TV_INLINE_LAMBDA __attribute__((always_inline))
#else
#define TV_INLINE inline
#define TV_INLINE_LAMBDA
#endif
