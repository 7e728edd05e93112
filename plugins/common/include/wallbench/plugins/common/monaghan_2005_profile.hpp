#pragma once
// The normal profile of Monaghan's (2005) boundary force, shared by `monaghan_2005` (which applies
// it from boundary particles) and `catenary_2np` (which applies it along the analytic normal of the
// 2nP curve). J. J. Monaghan, Rep. Prog. Phys. 68:1703–1759, 2005; as coded in PySPH
// MonaghanBoundaryForce:
//     F(q) = 2/3 (0 < q ≤ 2/3),  2q(1 − 3q/4) (2/3 < q ≤ 1),  ½(2 − q)² (1 < q ≤ 2),  0 otherwise
//     Γ(y) = (β/y) F(y/h), zero for y ≤ 0 (guarded before the division: the PySPH pitfall)
#include <cmath>

namespace wallbench::plugins::monaghan2005 {

inline double F(double q) {
  if (q <= 0.0) return 0.0;
  if (q <= 2.0 / 3.0) return 2.0 / 3.0;
  if (q <= 1.0) return 2.0 * q * (1.0 - 0.75 * q);
  if (q <= 2.0) return 0.5 * (2.0 - q) * (2.0 - q);
  return 0.0;
}

inline double Gamma(double y, double h, double beta) {
  if (!(y > 0.0)) return 0.0;
  return beta / y * F(y / h);
}

// dF/dq of the F above (derived from it: 0, 2 − 3q, −(2 − q), 0 on its four pieces).
inline double dF_dq(double q) {
  if (q <= 2.0 / 3.0) return 0.0;
  if (q <= 1.0) return 2.0 - 3.0 * q;
  if (q <= 2.0) return -(2.0 - q);
  return 0.0;
}

// |dΓ/dy|, the normal stiffness of Γ (derived from Γ = (β/y) F(y/h)):
//     dΓ/dy = β [F′(q)/(h y) − F(q)/y²];   = −(2/3) β / y² for q ≤ 2/3 (the 1/y layer next to the wall).
inline double Gamma_stiffness(double y, double h, double beta) {
  if (!(y > 0.0)) return 0.0;
  return std::abs(beta * (dF_dq(y / h) / (h * y) - F(y / h) / (y * y)));
}

}  // namespace wallbench::plugins::monaghan2005
