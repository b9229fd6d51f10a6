// Arc method: flags exactly the perimeter of a lattice block, also when perturbed by 0.3 L0;
// mirror images of a bed keep the bottom row off the surface.
#include <gtest/gtest.h>

#include "cpm/operators/particle_ops.hpp"
#include "test_util.hpp"

using namespace cpm;

static void run(double perturb, bool bed, unsigned seed) {
  const int nx = 24, ny = 14;
  const double L0 = 0.01, re = 2.1 * L0;
  ParticleStore ps;
  test::fill_lattice(ps, nx, ny, L0, perturb, seed);
  MirrorPlanes planes;
  if (bed) planes.add({Vec{0, 0}, Vec{0, 1}});
  CellGrid grid(Vec{-0.05, -0.05}, Vec{0.3, 0.2}, re);
  NeighborList nl;
  build_neighbor_list(ps, grid, planes, re, nl);
  Stencils st;
  compute_geometry(ps, nl, planes, re, st);
  std::vector<char> surf;
  std::vector<Real> normal;
  detect_free_surface(nl, st, 1.0 * L0, surf, normal);
  // Regular lattice: exactly the perimeter. Perturbed: never an interior particle, and (a
  // perturbed perimeter can be covered by chance) at least 97 % of the perimeter.
  int perim = 0, perim_found = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      bool perimeter = i == 0 || i == nx - 1 || j == ny - 1 || (j == 0 && !bed);
      const int k = j * nx + i;
      perim += perimeter;
      perim_found += perimeter && surf[k];
      if (perturb == 0.0 || !perimeter)
        EXPECT_EQ((bool)surf[k], perimeter) << "i=" << i << " j=" << j << " perturb " << perturb;
      if (surf[k] && j == ny - 1 && i > 0 && i < nx - 1) EXPECT_GT(normal[2 * k + 1], 0.5);
    }
  EXPECT_GE(perim_found, 0.97 * perim);
}

TEST(ArcMethod, RegularLatticePerimeter) { run(0.0, false, 1); }
TEST(ArcMethod, RegularLatticeOnBed) { run(0.0, true, 1); }
TEST(ArcMethod, PerturbedLatticePerimeter) {
  for (unsigned s = 1; s <= 5; ++s) run(0.3, false, s);
}
TEST(ArcMethod, PerturbedLatticeOnBed) {
  for (unsigned s = 1; s <= 5; ++s) run(0.3, true, s);
}

TEST(Pnd, LatticeValueMatchesInteriorParticles) {
  ParticleStore ps;
  test::fill_lattice(ps, 12, 12, 0.01, 0.0);
  MirrorPlanes planes;
  CellGrid grid(Vec{-0.05, -0.05}, Vec{0.2, 0.2}, 0.021);
  NeighborList nl;
  build_neighbor_list(ps, grid, planes, 0.021, nl);
  Stencils st;
  compute_geometry(ps, nl, planes, 0.021, st);
  std::vector<Real> n;
  compute_pnd(nl, st, 0.021, n);
  EXPECT_NEAR(n[6 * 12 + 6], lattice_pnd(0.01, 0.021), 1e-12);
}
