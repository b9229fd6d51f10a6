// EnclosedVoids (cpm.enclosed_voids: report / interior): a lattice block on a bed between two walls with a
// round hole inside it, a half-round hole on the bed, and a slot open to the air. Only the rim of
// the inner hole borders an enclosed void; the hole on the bed counts as open (a void against a
// wall), and the slot's sides, the top row and the particles far from any void do not either.
// With small_area (interior), two holes of four particles, one on the bed, are small, the big inner
// hole large. The particles are dealt to the ranks round-robin (no spatial order), so the answer
// must not depend on the rank count (run at 1, 2 and 4 ranks).
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <vector>

#include "cpm/operators/enclosed_voids.hpp"

using namespace cpm;

namespace {

constexpr double L0 = 0.01, kRe = 2.1 * L0;
constexpr int NX = 40, NY = 20;
const double hole[2] = {0.10, 0.10}, bed_hole[2] = {0.20, 0.0}, r_hole = 2.5 * L0;
const double slot_lo = 0.28, slot_hi = 0.32, slot_bottom = 0.12;

double dist(const double* a, const double* b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

struct Block {
  std::vector<double> pos;  // all particles, in global-id order
  Block() {
    for (int j = 0; j < NY; ++j)
      for (int i = 0; i < NX; ++i) {
        const double p[2] = {(i + 0.5) * L0, (j + 0.5) * L0};
        if (dist(p, hole) < r_hole || dist(p, bed_hole) < r_hole) continue;
        if (p[0] > slot_lo && p[0] < slot_hi && p[1] > slot_bottom) continue;
        pos.push_back(p[0]);
        pos.push_back(p[1]);
      }
  }
  int n() const { return (int)pos.size() / 2; }
};

MirrorPlanes flume_walls() {
  MirrorPlanes w;
  w.add({{0.0, 0.0}, {0.0, 1.0}});        // bed
  w.add({{0.0, 0.0}, {1.0, 0.0}});        // left wall
  w.add({{NX * L0, 0.0}, {-1.0, 0.0}});   // right wall
  return w;
}

// Runs find() on this rank's share (global ids k with k % size == rank) with every particle a
// candidate, and gathers the flags by global id on every rank.
std::vector<int> enclosed_flags(const Block& b, long& voids, const EnclosedVoids::Options& opt = {}) {
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<Real> x;
  std::vector<int> gid;
  for (int k = rank; k < b.n(); k += size) {
    x.push_back(b.pos[2 * k]);
    x.push_back(b.pos[2 * k + 1]);
    gid.push_back(k);
  }
  const int n = (int)gid.size();
  std::vector<char> cand((size_t)n, 1), enc;
  EnclosedVoids ev;
  voids = ev.find(MPI_COMM_WORLD, n, x.data(), flume_walls(), L0, kRe, cand, enc, opt);
  std::vector<int> loc(b.n(), 0), glob(b.n(), 0);
  for (int i = 0; i < n; ++i) loc[gid[i]] = enc[i];
  MPI_Allreduce(loc.data(), glob.data(), b.n(), MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return glob;
}

}  // namespace

TEST(EnclosedVoids, HolesAreEnclosedSlotIsOpen) {
  Block b;
  long voids = -1;
  const std::vector<int> enc = enclosed_flags(b, voids);
  EXPECT_GT(voids, 0);
  int rim = 0, bed_rim = 0;
  for (int k = 0; k < b.n(); ++k) {
    const double* p = &b.pos[2 * k];
    const double dh = dist(p, hole), db = dist(p, bed_hole);
    if (dh < r_hole + 0.3 * L0) {  // the hole's first ring (8 particles at 2.55 L0)
      EXPECT_EQ(enc[k], 1) << "rim particle of the inner hole at " << p[0] << ", " << p[1];
      rim += enc[k];
    } else if (db < r_hole + 0.3 * L0) {  // the hole on the bed (4 at 2.55 L0): against a wall
      EXPECT_EQ(enc[k], 0) << "rim particle of the bed hole at " << p[0] << ", " << p[1];
      ++bed_rim;
    } else if (dh > r_hole + 2.5 * L0) {
      // Far from the inner hole: the top row and the slot's sides see the open air, the rest no void.
      EXPECT_EQ(enc[k], 0) << "particle at " << p[0] << ", " << p[1];
    }
  }
  EXPECT_EQ(rim, 8);
  EXPECT_EQ(bed_rim, 4);  // all four looked at
}

TEST(EnclosedVoids, SameVoidCountAtEveryRankCount) {
  // The void-cell count of the whole grid is a global quantity: it equals the count of a
  // one-rank run of the same block (computed here on MPI_COMM_SELF by rank 0 and broadcast).
  Block b;
  long voids = -1;
  enclosed_flags(b, voids);
  int rank;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  long serial = 0;
  if (rank == 0) {
    std::vector<char> cand((size_t)b.n(), 1), enc;
    std::vector<Real> x(b.pos.begin(), b.pos.end());
    EnclosedVoids ev;
    serial = ev.find(MPI_COMM_SELF, b.n(), x.data(), flume_walls(), L0, kRe, cand, enc);
  }
  MPI_Bcast(&serial, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  EXPECT_EQ(voids, serial);
}

TEST(EnclosedVoids, OpenHoleIsNotEnclosed) {
  // The same block with the inner hole joined to the air by a vertical channel 3 L0 wide: its rim
  // now reaches the atmosphere, and nothing in the block is enclosed.
  Block b0;
  std::vector<double> pos;
  for (int k = 0; k < b0.n(); ++k) {
    const double* p = &b0.pos[2 * k];
    if (std::fabs(p[0] - hole[0]) < 1.5 * L0 && p[1] > hole[1]) continue;
    pos.push_back(p[0]);
    pos.push_back(p[1]);
  }
  Block b;
  b.pos = pos;
  long voids = -1;
  const std::vector<int> enc = enclosed_flags(b, voids);
  for (int k = 0; k < b.n(); ++k) {
    const double* p = &b.pos[2 * k];
    EXPECT_EQ(enc[k], 0) << "particle at " << p[0] << ", " << p[1];
  }
}

TEST(EnclosedVoids, SmallHolesAgainstTheBedToo) {
  // cpm.enclosed_voids: interior (Options: cells of L0/4, small_area): the block above with two
  // holes of four particles each opened by disorder, one inside and one on the bed. Both are small
  // (enclosed = 2), the one on the bed too; the inner hole of radius 2.5 L0 is large (1, it stays
  // at p = 0) and the large hole on the bed is open (0), as without small_area.
  const double small_in[2] = {0.36, 0.06}, small_bed[2] = {0.12, 0.0};
  Block b0;
  Block b;
  b.pos.clear();
  for (int k = 0; k < b0.n(); ++k) {
    const double* p = &b0.pos[2 * k];
    if (dist(p, small_in) < 0.75 * L0 || dist(p, small_bed) < 0.75 * L0) continue;
    b.pos.push_back(p[0]);
    b.pos.push_back(p[1]);
  }
  ASSERT_EQ(b.n(), b0.n() - 6);  // four inside, two on the bed (a half hole)
  EnclosedVoids::Options opt;
  opt.cell = 0.25;
  opt.small_area = 3.0;
  long voids = -1;
  const std::vector<int> enc = enclosed_flags(b, voids, opt);
  int in_rim = 0, bed_rim = 0;
  for (int k = 0; k < b.n(); ++k) {
    const double* p = &b.pos[2 * k];
    const double dh = dist(p, hole), db = dist(p, bed_hole);
    if (dist(p, small_in) < 1.7 * L0) {  // the first ring round the small hole (8 particles)
      EXPECT_EQ(enc[k], 2) << "rim of the small inner hole at " << p[0] << ", " << p[1];
      in_rim += enc[k] == 2;
    } else if (dist(p, small_bed) < 1.7 * L0) {
      EXPECT_EQ(enc[k], 2) << "rim of the small hole on the bed at " << p[0] << ", " << p[1];
      bed_rim += enc[k] == 2;
    } else if (dh < r_hole + 0.3 * L0) {
      EXPECT_EQ(enc[k], 1) << "rim of the large inner hole at " << p[0] << ", " << p[1];
    } else if (db < r_hole + 0.3 * L0) {
      EXPECT_EQ(enc[k], 0) << "rim of the large hole on the bed at " << p[0] << ", " << p[1];
    } else if (dh > r_hole + 2.5 * L0 && dist(p, small_in) > 2.5 * L0 && dist(p, small_bed) > 2.5 * L0) {
      EXPECT_EQ(enc[k], 0) << "particle at " << p[0] << ", " << p[1];
    }
  }
  EXPECT_GE(in_rim, 8);
  EXPECT_GE(bed_rim, 4);
  // Without small_area the hole on the bed is open, the inner one enclosed (1), as before.
  const std::vector<int> plain = enclosed_flags(b, voids);
  for (int k = 0; k < b.n(); ++k) {
    const double* p = &b.pos[2 * k];
    if (dist(p, small_bed) < 1.7 * L0) EXPECT_EQ(plain[k], 0) << p[0] << ", " << p[1];
  }
}
