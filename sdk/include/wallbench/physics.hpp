#pragma once
// Constants of one run, resolved from the scenario (defaults filled in), passed to every stage.
#include "wallbench/eos.hpp"
#include "wallbench/kernels.hpp"

namespace wallbench {

struct Physics {
  TaitEOS eos;                  // ρ0, c0, γ
  double gx = 0.0, gy = -9.81;  // gravity (m/s²)
  Kernel kernel;                // type and h
  double dx = 0.02;             // initial fluid spacing (m)
  double h = 0.026;             // smoothing length (m)
  double alpha = 0.1;           // Monaghan artificial viscosity α
  double beta = 0.0;            // Monaghan artificial viscosity β
  double eta_factor = 0.1;      // ϕ = eta_factor·h in Π_ij (dissertation eq. 2.44: ϕ ≈ 0.1h)
  double delta_sph = 0.0;       // δ of Molteni & Colagrossi (2009) density diffusion; 0 = off
  // δ-SPH variant: false = Molteni & Colagrossi (2009) as published, diffusing ρ_j − ρ_i; true =
  // Fourtakas et al. (2019) (DualSPHysics' default), diffusing only the departure from the
  // hydrostatic density, (ρ_j − ρ_i) − (ρ_j^H − ρ_i^H), so that a column at rest is not diffused.
  bool delta_hydrostatic = false;
  double delta_reference_height = 0.0;  // z of the hydrostatic free surface (m, along −g)
  double max_fall_height = 1.0;         // H used for scales (c0 default 10·√(2gH), LJ D = 5gH)
  double fluid_mass = 0.0;              // mass of one fluid particle (ρ0 dx²)
  double gravity_magnitude() const { return std::hypot(gx, gy); }
};

}  // namespace wallbench
