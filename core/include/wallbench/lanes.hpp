#pragma once
// Four double lanes for the pair loops, as a GCC/Clang vector type: arithmetic is element-wise, a
// scalar operand is broadcast, a comparison gives a mask of 0/−1 per lane. The compiler emits one
// AVX instruction per operation where the target has AVX (WALLBENCH_ARCH, docs/performance.md),
// two SSE2 instructions otherwise. The overloads for double let a formula be written once, as a
// template, for a scalar and for four lanes (kernels.hpp).
#include <cmath>
#include <cstring>

// Every function here is forced inline: a vector argument's calling convention differs between
// AVX and non-AVX code (GCC's -Wpsabi note), and no out-of-line copy must ever be shared between
// a core and a plugin built for different targets.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#define WALLBENCH_LANES_INLINE [[gnu::always_inline]] inline

namespace wallbench::lanes {

constexpr int kWidth = 4;
typedef double D __attribute__((vector_size(32)));
typedef long long M __attribute__((vector_size(32)));

WALLBENCH_LANES_INLINE D load(const double* p) { D v; std::memcpy(&v, p, sizeof v); return v; }
WALLBENCH_LANES_INLINE D broadcast(double a) { return D{a, a, a, a}; }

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
WALLBENCH_LANES_INLINE D sqrt(D a) { return D{std::sqrt(a[0]), std::sqrt(a[1]), std::sqrt(a[2]), std::sqrt(a[3])}; }

// Horizontal reductions, in a fixed order (deterministic for a given run layout).
WALLBENCH_LANES_INLINE double sum(D a) { return (a[0] + a[1]) + (a[2] + a[3]); }
WALLBENCH_LANES_INLINE double max_of(D a) { return max(max(a[0], a[1]), max(a[2], a[3])); }

}  // namespace wallbench::lanes

#undef WALLBENCH_LANES_INLINE
#pragma GCC diagnostic pop
