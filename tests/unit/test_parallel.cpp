// Decomposition, migration and halo with rank-encoded data (run at 1, 2 and 4 ranks): every
// particle owned exactly once by the owner of its cell, none lost, ids and data conserved; ghosts
// are exactly the other ranks' particles in adjacent cells, carrying their owners' data.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "cpm/parallel/halo.hpp"

using namespace cpm;

namespace {
const int kN = 4000;

void global_particle(int g, int round, double& x, double& y) {
  std::mt19937_64 rng(1000 * round + g);
  std::uniform_real_distribution<double> ux(0.0, 2.0), uy(0.0, 1.0);
  x = ux(rng);
  y = uy(rng);
}
}  // namespace

TEST(Parallel, MigrationAndHaloWithRankEncodedData) {
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  ParticleStore ps;
  auto h_enc = ps.add_real("encoded", 1, true);
  auto h_origin = ps.add_int("origin_rank", false);
  // Each rank starts with the particles g % size == rank.
  std::vector<int> mine;
  for (int g = 0; g < kN; ++g)
    if (g % size == rank) mine.push_back(g);
  ps.resize_local((int)mine.size());
  for (size_t k = 0; k < mine.size(); ++k) {
    global_particle(mine[k], 0, ps.real(ps.pos)[2 * k], ps.real(ps.pos)[2 * k + 1]);
    ps.integer(ps.gid)[k] = mine[k];
    ps.integer(h_origin)[k] = rank;
  }
  const double cut = 0.05;
  CellGrid grid(Vec{0, 0}, Vec{2, 1}, cut);
  std::vector<int> counts(grid.n_cells(), 0);
  for (int i = 0; i < ps.n_local(); ++i) ++counts[grid.cell_of(&ps.real(ps.pos)[2 * i])];
  Decomposition dec;
  dec.partition(grid, counts, MPI_COMM_WORLD);

  for (int round = 0; round < 3; ++round) {
    if (round > 0) {  // move every particle to a new random place, then migrate
      for (int i = 0; i < ps.n_local(); ++i)
        global_particle((int)ps.integer(ps.gid)[i], round, ps.real(ps.pos)[2 * i], ps.real(ps.pos)[2 * i + 1]);
    }
    EXPECT_EQ(migrate(ps, grid, dec, MPI_COMM_WORLD), 0);
    // Owned exactly once, by the owner of the cell; origin data travelled with the particle.
    for (int i = 0; i < ps.n_local(); ++i) {
      EXPECT_EQ(dec.owner(grid.cell_of(&ps.real(ps.pos)[2 * i])), rank);
      EXPECT_EQ(ps.integer(h_origin)[i], ps.integer(ps.gid)[i] % size);
    }
    long nl = ps.n_local(), ntot = 0;
    MPI_Allreduce(&nl, &ntot, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
    EXPECT_EQ(ntot, kN);
    std::vector<int> ids(ps.n_local()), all_counts(size), disp(size + 1, 0);
    for (int i = 0; i < ps.n_local(); ++i) ids[i] = (int)ps.integer(ps.gid)[i];
    int n_here = ps.n_local();
    MPI_Allgather(&n_here, 1, MPI_INT, all_counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 0; r < size; ++r) disp[r + 1] = disp[r] + all_counts[r];
    std::vector<int> all(disp[size]);
    MPI_Allgatherv(ids.data(), n_here, MPI_INT, all.data(), all_counts.data(), disp.data(), MPI_INT, MPI_COMM_WORLD);
    std::sort(all.begin(), all.end());
    for (int g = 0; g < kN; ++g) ASSERT_EQ(all[g], g);

    // Halo: encode the owner rank in the data.
    for (int i = 0; i < ps.n_local(); ++i) ps.real(h_enc)[i] = 1e6 * rank + ps.integer(ps.gid)[i];
    Halo halo;
    halo.build_plan(ps, grid, dec, MPI_COMM_WORLD);
    halo.exchange_all(ps, MPI_COMM_WORLD);
    std::map<int, int> ghost_of;
    for (int k = ps.n_local(); k < ps.n_total(); ++k) {
      int g = (int)ps.integer(ps.gid)[k];
      double x, y;
      global_particle(g, round, x, y);
      Real p[2] = {x, y};
      int owner = dec.owner(grid.cell_of(p));
      EXPECT_NE(owner, rank);
      EXPECT_EQ(ps.real(h_enc)[k], 1e6 * owner + g);
      EXPECT_DOUBLE_EQ(ps.real(ps.pos)[2 * k], x);
      EXPECT_EQ(ghost_of.count(g), 0u) << "ghost received twice";
      ghost_of[g] = k;
    }
    // Brute force: every other-rank particle within the cutoff of an owned one is a ghost.
    for (int g = 0; g < kN; ++g) {
      double x, y;
      global_particle(g, round, x, y);
      Real p[2] = {x, y};
      if (dec.owner(grid.cell_of(p)) == rank) continue;
      bool needed = false;
      for (int i = 0; i < ps.n_local() && !needed; ++i) {
        double dx = ps.real(ps.pos)[2 * i] - x, dy = ps.real(ps.pos)[2 * i + 1] - y;
        needed = dx * dx + dy * dy < cut * cut;
      }
      if (needed) EXPECT_EQ(ghost_of.count(g), 1u) << "missing ghost " << g;
    }
    // A partial update reuses the plan.
    for (int i = 0; i < ps.n_local(); ++i) ps.real(h_enc)[i] = -(1e6 * rank + ps.integer(ps.gid)[i]);
    halo.update(ps, {h_enc}, {}, MPI_COMM_WORLD);
    for (auto [g, k] : ghost_of) EXPECT_LT(ps.real(h_enc)[k], 0.0);
  }
  if (size > 1) EXPECT_FALSE(dec.neighbour_ranks().empty());
}
