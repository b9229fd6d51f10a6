#pragma once
// Helpers shared by the unit tests: lattices of particles and deterministic noise.
#include <cstdint>
#include <random>
#include <vector>

#include "cpm/particles/particle_store.hpp"

namespace cpm::test {

// nx x ny lattice of spacing L0 starting at (x0 + L0/2, y0 + L0/2), each point moved by up to
// perturb * L0 (uniform, fixed seed).
inline void fill_lattice(ParticleStore& ps, int nx, int ny, double L0, double perturb,
                         unsigned seed = 7, double x0 = 0, double y0 = 0) {
  ps.resize_local(nx * ny);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int k = j * nx + i;
      ps.real(ps.pos)[2 * k] = x0 + (i + 0.5) * L0 + perturb * L0 * u(rng);
      ps.real(ps.pos)[2 * k + 1] = y0 + (j + 0.5) * L0 + perturb * L0 * u(rng);
      ps.integer(ps.gid)[k] = k;
    }
}

}  // namespace cpm::test
