// Cell-list neighbours (with ghosts and mirror images) identical to an O(N^2) search.
#include <gtest/gtest.h>

#include <random>

#include "cpm/neighbor/neighbor_list.hpp"

using namespace cpm;

static void random_particles(ParticleStore& ps, int n_local, int n_ghost, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, 1.0), uy(0.0, 0.5);
  ps.resize_local(n_local);
  ps.resize_ghost(n_ghost);
  for (int i = 0; i < n_local + n_ghost; ++i) {
    ps.real(ps.pos)[2 * i] = ux(rng);
    ps.real(ps.pos)[2 * i + 1] = uy(rng);
    ps.integer(ps.gid)[i] = 1000 + i * 7 % 13 + 13 * i;
  }
  // A few particles in the corners, so corner (double) mirrors are exercised.
  for (int k = 0; k < 8; ++k) {
    ps.real(ps.pos)[2 * k] = (k % 2 ? 0.995 : 0.005) - (k % 2 ? 1 : -1) * 0.003 * (k / 2);
    ps.real(ps.pos)[2 * k + 1] = 0.004 + 0.003 * (k / 2);
  }
}

TEST(NeighborList, CellListEqualsBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    ParticleStore ps;
    random_particles(ps, 1500, 300, seed);
    MirrorPlanes planes;
    planes.add({Vec{0, 0}, Vec{0, 1}});   // bed
    planes.add({Vec{0, 0}, Vec{1, 0}});   // left wall
    planes.add({Vec{1, 0}, Vec{-1, 0}});  // right wall
    const double cut = 0.031;
    CellGrid grid(Vec{0, 0}, Vec{1, 0.5}, cut);
    NeighborList a, b;
    build_neighbor_list(ps, grid, planes, cut, a);
    build_neighbor_list_brute(ps, planes, cut, b);
    ASSERT_EQ(a.offset, b.offset);
    ASSERT_EQ(a.index, b.index);
    ASSERT_EQ(a.mask, b.mask);
    long images = 0, corner = 0;
    for (auto m : a.mask) {
      images += m != 0;
      corner += m != 0 && (m & (m - 1)) != 0;
    }
    EXPECT_GT(images, 100);
    EXPECT_GT(corner, 0);
  }
}

TEST(NeighborList, MirrorImagesOfAWallParticle) {
  ParticleStore ps;
  ps.resize_local(1);
  ps.real(ps.pos)[0] = 0.005;
  ps.real(ps.pos)[1] = 0.005;
  MirrorPlanes planes;
  planes.add({Vec{0, 0}, Vec{0, 1}});
  planes.add({Vec{0, 0}, Vec{1, 0}});
  CellGrid grid(Vec{0, 0}, Vec{0.1, 0.1}, 0.021);
  NeighborList nl;
  build_neighbor_list(ps, grid, planes, 0.021, nl);
  // Its own images across the bed, the wall and the corner.
  ASSERT_EQ(nl.count(0), 3);
  Real img[2];
  planes.reflect(3, ps.real(ps.pos), img);
  EXPECT_DOUBLE_EQ(img[0], -0.005);
  EXPECT_DOUBLE_EQ(img[1], -0.005);
}
