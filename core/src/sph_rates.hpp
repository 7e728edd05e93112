#pragma once
// The SPH rates of the fixed core (dissertation eq. 2.42), templated on the kernel so the pair
// loops inline W′(r): no virtual call or branch on a treatment per pair.
//
//   dρ_i/dt = Σ_j m_j v_ij·∇_iW_ij                                     (continuity)
//   dv_i/dt = −Σ_j m_j (P_i/ρ_i² + P_j/ρ_j² + Π_ij) ∇_iW_ij + g          (momentum)
//   Π_ij = (−α c̄ φ + β φ²)/ρ̄  if v_ij·x_ij < 0, φ = h v_ij·x_ij/(r² + ϕ²), ϕ = 0.1h   (eqs. 2.44–2.49)
//   δ-SPH (Molteni & Colagrossi 2009, eq. 9): dρ_i/dt += δ h c0 Σ_j 2(ρ_j − ρ_i) (x_ji·∇_iW_ij)/(r²+ϕ²) V_j;
//   variant Fourtakas et al. (2019): ρ_j − ρ_i → (ρ_j − ρ_i) − (ρ_j^H − ρ_i^H), ρ^H hydrostatic
//
// Each particle gathers over its neighbours (no scatter), so OpenMP needs no atomics, and since
// every pair term is computed with symmetric expressions, F_ji = −F_ij bitwise: total momentum
// is conserved to the round-off of the final sums.
#include <algorithm>
#include <cmath>
#include <vector>

#include "wallbench/neighbour_grid.hpp"
#include "wallbench/particles.hpp"
#include "wallbench/physics.hpp"

namespace wallbench::detail {

struct Rates {
  std::vector<double> ax, ay;     // pressure part of fluid–fluid acceleration
  std::vector<double> vax, vay;   // artificial-viscosity part of fluid–fluid acceleration
  std::vector<double> drho;       // continuity, fluid–fluid
  std::vector<double> ddiff;      // δ-SPH density diffusion
  std::vector<int> neighbours;    // fluid neighbours within the support (free-surface / spray tests)
  std::vector<double> mu_max;     // max_j |h v_ij·x_ij/(r²+ϕ²)| (viscous time-step criterion)
  std::vector<double> p_over_rho2; // P/ρ² per fluid particle, computed once per evaluation
  std::vector<double> rho_hydro;  // hydrostatic density at the particle's depth (Fourtakas δ-SPH), else 0
  WallTerms wall;                 // everything the wall adds (core-summed wall particles + plugin terms)
  void resize(std::size_t n) {
    for (auto* v : {&ax, &ay, &vax, &vay, &drho, &ddiff, &mu_max, &p_over_rho2, &rho_hydro}) v->assign(n, 0.0);
    neighbours.assign(n, 0);
    wall.resize_and_zero(n);
  }
};

template <class K>
void compute_rates(const K& kernel, const Physics& ph, const FluidParticles& f, const NeighbourGrid& fgrid,
                   const WallParticles* wall, const NeighbourGrid* wgrid, Rates& out) {
  const std::size_t n = f.size();
  const double h = ph.h, eta2 = (ph.eta_factor * h) * (ph.eta_factor * h);
  const double alpha = ph.alpha, beta = ph.beta, support = kernel.support();
  const double delta_coef = ph.delta_sph * h * ph.eos.c0;
  const double* __restrict x = f.x.data();
  const double* __restrict y = f.y.data();
  const double* __restrict vx = f.vx.data();
  const double* __restrict vy = f.vy.data();
  const double* __restrict rho = f.rho.data();
  const double* __restrict p = f.p.data();
  const double* __restrict c = f.c.data();
  const double* __restrict m = f.mass.data();
  const bool with_wall = wall && wgrid && wall->joins_sums && wall->size() > 0;
  double* __restrict pr2 = out.p_over_rho2.data();
  double* __restrict rho_h = out.rho_hydro.data();
  const double gmag = ph.gravity_magnitude();
  const bool hydro = delta_coef > 0.0 && ph.delta_hydrostatic && gmag > 0.0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    pr2[i] = p[i] / (rho[i] * rho[i]);
    // Fourtakas et al. (2019), eq. 11: ρ^H from the depth below the reference free surface (Tait).
    if (hydro) rho_h[i] = ph.eos.density(ph.eos.rho0 * gmag * std::max(0.0, ph.delta_reference_height + (ph.gx * x[i] + ph.gy * y[i]) / gmag));
  }

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i], vxi = vx[i], vyi = vy[i], rhoi = rho[i], ci = c[i];
    const double pi_rho2 = pr2[i];
    double ax = 0, ay = 0, vax = 0, vay = 0, drho = 0, ddiff = 0, mu_max = 0;
    int count = 0;
    fgrid.for_each_neighbour(xi, yi, x, y, support, [&](std::uint32_t j, double dx, double dy, double r2) {
      if (r2 <= 0.0) return;  // itself (or an exactly coincident particle: no direction)
      const double fr = kernel.dw_dr_over_r(std::sqrt(r2));  // ∇_iW_ij = x_ij · W′(r)/r
      const double gx = dx * fr, gy = dy * fr;
      const double dvx = vxi - vx[j], dvy = vyi - vy[j];
      const double mj = m[j];
      drho += mj * (dvx * gx + dvy * gy);
      const double pterm = pi_rho2 + pr2[j];
      ax -= mj * pterm * gx;
      ay -= mj * pterm * gy;
      const double vdotx = dvx * dx + dvy * dy;
      if (vdotx < 0.0) {
        const double mu = h * vdotx / (r2 + eta2);
        const double pi_ij = (-alpha * 0.5 * (ci + c[j]) * mu + beta * mu * mu) / (0.5 * (rhoi + rho[j]));
        vax -= mj * pi_ij * gx;
        vay -= mj * pi_ij * gy;
        mu_max = std::max(mu_max, -mu);
      }
      if (delta_coef > 0.0) {
        const double jump = hydro ? (rho[j] - rhoi) - (rho_h[j] - rho_h[i]) : rho[j] - rhoi;
        ddiff += delta_coef * 2.0 * jump * (-(dx * gx + dy * gy)) / (r2 + eta2) * mj / rho[j];
      }
      ++count;
    });
    out.ax[i] = ax; out.ay[i] = ay; out.vax[i] = vax; out.vay[i] = vay;
    out.drho[i] = drho; out.ddiff[i] = ddiff; out.neighbours[i] = count;

    // Wall particles that join the sums: the same equations with the wall particle's state. Their
    // whole contribution (pressure, viscosity, continuity) is booked as wall terms for the ledger.
    double wax = 0, way = 0, wdrho = 0;
    if (with_wall) {
      const double* wx = wall->x.data(); const double* wy = wall->y.data();
      const double* wvx = wall->vx.data(); const double* wvy = wall->vy.data();
      const double* wrho = wall->rho.data(); const double* wp = wall->p.data();
      const double* wc = wall->c.data(); const double* wm = wall->mass.data();
      wgrid->for_each_neighbour(xi, yi, wx, wy, support, [&](std::uint32_t b, double dx, double dy, double r2) {
        if (r2 <= 0.0) return;
        const double fr = kernel.dw_dr_over_r(std::sqrt(r2));
        const double gx = dx * fr, gy = dy * fr;
        const double dvx = vxi - wvx[b], dvy = vyi - wvy[b];
        const double mb = wm[b];
        wdrho += mb * (dvx * gx + dvy * gy);
        double pterm = pi_rho2 + wp[b] / (wrho[b] * wrho[b]);
        const double vdotx = dvx * dx + dvy * dy;
        if (vdotx < 0.0) {
          const double mu = h * vdotx / (r2 + eta2);
          pterm += (-alpha * 0.5 * (ci + wc[b]) * mu + beta * mu * mu) / (0.5 * (rhoi + wrho[b]));
          mu_max = std::max(mu_max, -mu);
        }
        wax -= mb * pterm * gx;
        way -= mb * pterm * gy;
      });
    }
    out.wall.ax[i] = wax; out.wall.ay[i] = way; out.wall.drho[i] = wdrho;
    out.mu_max[i] = mu_max;
  }
}

// dρ_b/dt of wall particles from their fluid neighbours (Crespo et al. 2007, eq. 2: the boundary
// particles obey the same continuity equation), into wall.drho.
template <class K>
void compute_wall_density_rate(const K& kernel, const FluidParticles& f, const NeighbourGrid& fgrid, WallParticles& wall) {
  const std::size_t nb = wall.size();
  const double support = kernel.support();
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < nb; ++b) {
    const double xb = wall.x[b], yb = wall.y[b], vxb = wall.vx[b], vyb = wall.vy[b];
    double drho = 0.0;
    fgrid.for_each_neighbour(xb, yb, f.x.data(), f.y.data(), support, [&](std::uint32_t j, double dx, double dy, double r2) {
      if (r2 <= 0.0) return;
      const double fr = kernel.dw_dr_over_r(std::sqrt(r2));
      drho += f.mass[j] * ((vxb - f.vx[j]) * dx * fr + (vyb - f.vy[j]) * dy * fr);
    });
    wall.drho[b] = drho;
  }
}

}  // namespace wallbench::detail
