// The wave gauges' top-of-water height (operators/surface_gauge.hpp), at 1, 2 and 4 ranks with
// the surface particles dealt out round-robin: a flat surface over the floor of an air void reads
// the surface, not a mean with the floor; a single-valued sloped surface keeps every particle of
// the window (the plain weighted mean); a dry gauge is NaN; the band is measured from the
// highest particle of the window.
#include <gtest/gtest.h>

#include <cmath>

#include "cpm/operators/surface_gauge.hpp"

using namespace cpm;

namespace {
const double L0 = 0.005, kWin = 1.5 * L0, kBand = 1.5 * L0;

struct Points {
  std::vector<Real> mine;  // this rank's share
  std::vector<Real> all;
  void add(double x, double y, int k) {
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    all.push_back(x);
    all.push_back(y);
    if (k % size == rank) {
      mine.push_back(x);
      mine.push_back(y);
    }
  }
};

// Weighted mean of the plain (old) definition: every point within the window.
double plain_mean(const std::vector<Real>& p, double xg) {
  double s = 0, w = 0;
  for (size_t k = 0; k < p.size() / 2; ++k) {
    double d = std::fabs(p[2 * k] - xg);
    if (d >= kWin) continue;
    s += (1 - d / kWin) * p[2 * k + 1];
    w += 1 - d / kWin;
  }
  return s / w;
}
}  // namespace

TEST(SurfaceGauge, VoidFloorUnderTheSurfaceIsLeftOut) {
  Points p;
  int k = 0;
  // Surface at y = 0.14 along 0 < x < 0.2, a void floor at y = 0.12 (4 L0 below) for 0.08 < x < 0.12.
  for (int i = 0; i < 40; ++i) p.add((i + 0.5) * L0 + 0.0003 * std::sin(i), 0.14, k++);
  for (int i = 16; i < 24; ++i) p.add((i + 0.5) * L0, 0.12, k++);
  std::vector<Real> gx = {0.1, 0.0412, 0.5};
  std::vector<double> top;
  surface_top_heights(p.mine, gx, kWin, kBand, MPI_COMM_WORLD, top);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_NEAR(top[0], 0.14, 1e-14);  // the old mean would read about 0.13
  EXPECT_LT(plain_mean(p.all, 0.1), 0.135);
  EXPECT_NEAR(top[1], 0.14, 1e-14);
  EXPECT_TRUE(std::isnan(top[2]));  // dry
}

TEST(SurfaceGauge, SlopedSurfaceKeepsTheWholeWindow) {
  Points p;
  // A single-valued surface of slope 0.4 (below band / (2 window) = 0.5), slightly disordered.
  for (int i = 0; i < 60; ++i) {
    double x = (i + 0.5) * L0 + 0.1 * L0 * std::sin(3.0 * i);
    p.add(x, 0.1 + 0.4 * x + 0.0002 * std::cos(5.0 * i), i);
  }
  std::vector<Real> gx = {0.05, 0.1013, 0.2};
  std::vector<double> top;
  surface_top_heights(p.mine, gx, kWin, kBand, MPI_COMM_WORLD, top);
  for (size_t g = 0; g < gx.size(); ++g) EXPECT_NEAR(top[g], plain_mean(p.all, gx[g]), 1e-14) << "gauge " << g;
}

TEST(SurfaceGauge, BandIsMeasuredFromTheHighestParticle) {
  Points p;
  // Three particles in the window at 0.10, 0.105 and 0.109 m: a band of 0.005 m keeps the upper two.
  p.add(0.200, 0.100, 0);
  p.add(0.202, 0.105, 1);
  p.add(0.198, 0.109, 2);
  std::vector<Real> gx = {0.2};
  std::vector<double> top;
  surface_top_heights(p.mine, gx, kWin, 0.005, MPI_COMM_WORLD, top);
  double w1 = 1 - 0.002 / kWin, w2 = 1 - 0.002 / kWin;
  EXPECT_NEAR(top[0], (w1 * 0.105 + w2 * 0.109) / (w1 + w2), 1e-14);
  surface_top_heights(p.mine, gx, kWin, 0.0, MPI_COMM_WORLD, top);  // band 0: the highest only
  EXPECT_NEAR(top[0], 0.109, 1e-14);
  surface_top_heights(p.mine, gx, kWin, 1.0, MPI_COMM_WORLD, top);  // a wide band: the plain mean
  EXPECT_NEAR(top[0], plain_mean(p.all, 0.2), 1e-14);
}
