#pragma once
// Double lanes for the pair loops, as a GCC/Clang vector type: arithmetic is element-wise, a
// scalar operand is broadcast, a comparison gives a mask of 0/−1 per lane. Four lanes where the
// target has AVX (one instruction per operation; WALLBENCH_ARCH, docs/performance.md), two on a
// target with only SSE2 (wider vectors there are split by the compiler into slow sequences). The
// overloads for double let a formula be written once, as a template, for a scalar and for the
// lanes (kernels.hpp).
#include <cmath>
#include <cstring>

// Every function here is forced inline: a vector argument's calling convention differs between
// AVX and non-AVX code (GCC's -Wpsabi note), and no out-of-line copy must ever be shared between
// a core and a plugin built for different targets.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#define WALLBENCH_LANES_INLINE [[gnu::always_inline]] inline

namespace wallbench::lanes {

#if defined(__AVX__)
constexpr int kWidth = 4;
#else
constexpr int kWidth = 2;
#endif
typedef double D __attribute__((vector_size(8 * kWidth)));
typedef long long M __attribute__((vector_size(8 * kWidth)));

WALLBENCH_LANES_INLINE D load(const double* p) {
  D v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
WALLBENCH_LANES_INLINE void store(double* p, D v) { std::memcpy(p, &v, sizeof v); }
WALLBENCH_LANES_INLINE D broadcast(double a) {
  D v = {};
  return v + a;
}
// {0, 1, …, kWidth − 1}: each lane's offset within a group.
WALLBENCH_LANES_INLINE D iota() {
  D v = {};
  for (int l = 0; l < kWidth; ++l) v[l] = l;
  return v;
}

WALLBENCH_LANES_INLINE double select(bool m, double a, double b) { return m ? a : b; }
WALLBENCH_LANES_INLINE D select(M m, D a, D b) { return m ? a : b; }
WALLBENCH_LANES_INLINE D select(M m, double a, double b) { return m ? broadcast(a) : broadcast(b); }

WALLBENCH_LANES_INLINE double max(double a, double b) { return a < b ? b : a; }
WALLBENCH_LANES_INLINE D max(D a, D b) { return a < b ? b : a; }
WALLBENCH_LANES_INLINE D max(D a, double b) { return max(a, broadcast(b)); }
WALLBENCH_LANES_INLINE double min(double a, double b) { return b < a ? b : a; }
WALLBENCH_LANES_INLINE D min(D a, D b) { return b < a ? b : a; }
WALLBENCH_LANES_INLINE D min(D a, double b) { return min(a, broadcast(b)); }

WALLBENCH_LANES_INLINE double sqrt(double a) { return std::sqrt(a); }
// Written per lane; with -fno-math-errno the compiler fuses the four into one vector square root.
WALLBENCH_LANES_INLINE D sqrt(D a) {
  D r;
  for (int l = 0; l < kWidth; ++l) r[l] = std::sqrt(a[l]);
  return r;
}

// Horizontal reductions, in a fixed order (deterministic for a given build).
WALLBENCH_LANES_INLINE double sum(D a) {
  if constexpr (kWidth == 4)
    return (a[0] + a[1]) + (a[2] + a[3]);
  else
    return a[0] + a[1];
}
WALLBENCH_LANES_INLINE double max_of(D a) {
  if constexpr (kWidth == 4)
    return max(max(a[0], a[1]), max(a[2], a[3]));
  else
    return max(a[0], a[1]);
}

}  // namespace wallbench::lanes

#undef WALLBENCH_LANES_INLINE
#pragma GCC diagnostic pop
