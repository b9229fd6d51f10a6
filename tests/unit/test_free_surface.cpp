// Arc method: flags exactly the perimeter of a lattice block, also when perturbed by 0.3 L0;
// mirror images of a bed keep the bottom row off the surface.
#include <gtest/gtest.h>

#include "cpm/operators/particle_ops.hpp"
#include "test_util.hpp"

using namespace cpm;

// Neighbour list and geometry of all particles of ps within re.
static void geometry(const ParticleStore& ps, const MirrorPlanes& planes, const CellGrid& grid, double re,
                     NeighborList& nl, Stencils& st) {
  build_neighbor_list(ps, grid, planes, re, nl);
  compute_geometry(ps, nl, planes, re, st);
}

// Particles at x0 + rel[k] L0 (offsets in units of the spacing), global ids 0..n-1.
static void place(ParticleStore& ps, const double (*rel)[2], int n, double L0, double x0, double y0) {
  ps.resize_local(n);
  for (int k = 0; k < n; ++k) {
    ps.integer(ps.gid)[k] = k;
    ps.real(ps.pos)[2 * k] = x0 + rel[k][0] * L0;
    ps.real(ps.pos)[2 * k + 1] = y0 + rel[k][1] * L0;
  }
}

// A hand-built particle set (from a flume snapshot) with its walls, neighbour list and geometry,
// for the arc-method checks on its particle 0.
struct Cluster {
  ParticleStore ps;
  MirrorPlanes planes;
  NeighborList nl;
  Stencils st;
  std::vector<char> surf;
  std::vector<Real> normal;
  Cluster(const double (*rel)[2], int n, double L0, double x0, double y0, std::vector<MirrorPlane> walls,
          Vec lo, Vec hi) {
    place(ps, rel, n, L0, x0, y0);
    for (const auto& w : walls) planes.add(w);
    const double re = 2.1 * L0;
    geometry(ps, planes, CellGrid(lo, hi, re), re, nl, st);
  }
};

static void run(double perturb, bool bed, unsigned seed, double min_gap = 0) {
  const int nx = 24, ny = 14;
  const double L0 = 0.01, re = 2.1 * L0;
  ParticleStore ps;
  test::fill_lattice(ps, nx, ny, L0, perturb, seed);
  MirrorPlanes planes;
  if (bed) planes.add({Vec{0, 0}, Vec{0, 1}});
  NeighborList nl;
  Stencils st;
  geometry(ps, planes, CellGrid(Vec{-0.05, -0.05}, Vec{0.3, 0.2}, re), re, nl, st);
  std::vector<char> surf;
  std::vector<Real> normal;
  detect_free_surface(nl, st, 1.0 * L0, surf, normal, min_gap);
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

// cpm.arc_min_gap = 5 deg changes none of the above: a flat surface particle's open arc is
// 60 deg, a perturbed one's rarely below 5.
TEST(ArcMethod, MinimumGapKeepsThePerimeter) {
  run(0.0, false, 1, 5 * M_PI / 180);
  run(0.0, true, 1, 5 * M_PI / 180);
  for (unsigned s = 1; s <= 5; ++s) run(0.3, true, s, 5 * M_PI / 180);
}

// A particle held half a spacing off a decelerating paddle, its neighbours in a staggered
// column (from a snapshot of the 10 mm flume, t = 0.704 s): the arc method leaves a sliver of
// under a degree open, and p = 0 there took the pressure of the whole column near the paddle
// from 1,700 to 200-500 Pa for a few steps (paddle force down by 117 N/m). With a minimum gap
// of 5 deg it is interior, and so it is with the paddle's skin (the default).
TEST(ArcMethod, SliverBesideAWallIsNoSurface) {
  const double L0 = 0.01;
  const double rel[][2] = {{0.000, 0.000},  {0.468, -0.427}, {0.457, 1.023}, {1.112, -0.142}, {0.000, 1.558},
                           {0.000, -1.740}, {1.111, 1.367},  {0.517, -1.690}, {1.831, -0.190}, {1.140, -1.700}};
  Cluster c(rel, sizeof(rel) / sizeof(rel[0]), L0, 0.1, 0.1, {{Vec{0.1 - 0.5 * L0, 0.0}, Vec{1, 0}}},
            Vec{0.0, 0.0}, Vec{0.2, 0.2});
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal);
  EXPECT_TRUE(c.surf[0]) << "the configuration no longer leaves a sliver: the test proves nothing";
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal, 5 * M_PI / 180);
  EXPECT_FALSE(c.surf[0]);
  const ArcWalls walls{&c.planes, c.ps.real(c.ps.pos), 0.5 * L0};
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal, 0, &walls);
  EXPECT_FALSE(c.surf[0]);
}

// A particle in the corner of the paddle and the bed, half a spacing from the paddle and 0.92
// from the bed (from a snapshot of the 5 mm flume, t = 0.706 s, where it flipped between
// surface and interior every step and the pressure at the paddle's foot swung between 0.3 and
// 6.5 kPa): the corner image is 2.1 L0 away, beyond the circles' reach, and an arc of about
// 7 deg towards the corner stays open, wider than the minimum gap. The walls' skin covers it.
TEST(ArcMethod, CornerSliverIsCoveredByTheWallSkin) {
  const double L0 = 0.005, re = 2.1 * L0;
  const double rel[][2] = {{0.000, 0.000}, {0.503, -0.305}, {1.139, -0.150}, {0.000, 1.154},
                           {1.080, 1.053}, {0.507, 1.681},  {1.822, -0.069}};
  const double x0 = 0.1, y0 = 0.9159 * L0;
  Cluster c(rel, sizeof(rel) / sizeof(rel[0]), L0, x0, y0,
            {{Vec{0.0, 0.0}, Vec{0, 1}}, {Vec{x0 - 0.5 * L0, 0.0}, Vec{1, 0}}}, Vec{0.05, -0.05}, Vec{0.2, 0.1});
  const double min_gap = 5 * M_PI / 180;
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal, min_gap);
  EXPECT_TRUE(c.surf[0]) << "the configuration no longer leaves a corner arc open: the test proves nothing";
  EXPECT_LT(c.normal[1], -0.5) << "the open arc points down into the corner";
  const ArcWalls walls{&c.planes, c.ps.real(c.ps.pos), 0.5 * L0};
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal, min_gap, &walls);
  EXPECT_FALSE(c.surf[0]);
  // The skin does not hide a real surface next to a wall: the top particle of a column standing
  // half a spacing off a wall still has its open arc upwards.
  {
    ParticleStore col;
    test::fill_lattice(col, 6, 8, L0, 0.0, 1);
    MirrorPlanes walls2;
    walls2.add({Vec{0.0, 0.0}, Vec{0, 1}});
    walls2.add({Vec{0.0, 0.0}, Vec{1, 0}});
    NeighborList nl2;
    Stencils st2;
    geometry(col, walls2, CellGrid(Vec{-0.05, -0.05}, Vec{0.1, 0.1}, re), re, nl2, st2);
    const ArcWalls w2{&walls2, col.real(col.pos), 0.5 * L0};
    detect_free_surface(nl2, st2, 1.0 * L0, c.surf, c.normal, min_gap, &w2);
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 6; ++i)
        EXPECT_EQ((bool)c.surf[j * 6 + i], j == 7 || i == 5) << "i=" << i << " j=" << j;
  }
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

// The MPS Laplacian 2 d / (lambda n0) sum_j w (f_j - f_i) of the viscosity part's free-surface
// form, with lambda n0 = lattice_moment(L0, r_e, 2): exact for x^2 (2), x^2 + y^2 (4) and xy (0)
// at an interior lattice particle, and its coefficient sum is 2 d / lambda (n_i = n0).
TEST(Pnd, MpsLaplacianFromLatticeMomentIsExactOnQuadratics) {
  const double L0 = 0.01, re = 2.1 * L0;
  ParticleStore ps;
  test::fill_lattice(ps, 12, 12, L0, 0.0);
  MirrorPlanes planes;
  CellGrid grid(Vec{-0.05, -0.05}, Vec{0.2, 0.2}, re);
  NeighborList nl;
  build_neighbor_list(ps, grid, planes, re, nl);
  Stencils st;
  compute_geometry(ps, nl, planes, re, st);
  const double coef = 2.0 * kDim / lattice_moment(L0, re, 2);
  EXPECT_NEAR(lattice_moment(L0, re, 0), lattice_pnd(L0, re), 1e-14);
  const int i = 6 * 12 + 6;
  double lxx = 0, lrr = 0, lxy = 0, csum = 0;
  for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
    if (!st.valid[e]) continue;
    const double hx = st.dx[(size_t)e * kDim], hy = st.dx[(size_t)e * kDim + 1];
    const double c = coef * (re / st.r[e] - 1);
    lxx += c * hx * hx;
    lrr += c * (hx * hx + hy * hy);
    lxy += c * hx * hy;
    csum += c;
  }
  EXPECT_NEAR(lxx, 2.0, 1e-12);
  EXPECT_NEAR(lrr, 4.0, 1e-12);
  EXPECT_NEAR(lxy, 0.0, 1e-12);
  EXPECT_NEAR(csum * lattice_moment(L0, re, 2) / lattice_pnd(L0, re), 2.0 * kDim, 1e-9);
}

// Angular-gap criterion: on a lattice an interior particle sees 45 deg at most, the top row
// 180 deg (gap pointing up); with 0.2 L0 perturbation no interior particle reaches 90 deg, and a
// particle pushed half a spacing above the top row, whose crowded neighbours cover its arc-method
// circle, still shows a gap of more than 90 deg.
TEST(AngularGap, LatticeInteriorSurfaceAndPushedParticle) {
  for (double perturb : {0.0, 0.2}) {
    const int nx = 20, ny = 12;
    const double L0 = 0.01, re = 2.1 * L0;
    ParticleStore ps;
    test::fill_lattice(ps, nx, ny, L0, perturb, 3);
    MirrorPlanes planes;
    NeighborList nl;
    Stencils st;
    geometry(ps, planes, CellGrid(Vec{-0.05, -0.05}, Vec{0.3, 0.2}, re), re, nl, st);
    for (int j = 2; j < ny - 2; ++j)
      for (int i = 2; i < nx - 2; ++i) {
        Real g = max_angular_gap(nl, st, j * nx + i, re);
        if (perturb == 0.0) EXPECT_NEAR(g, M_PI / 4, 1e-9) << i << "," << j;
        EXPECT_LT(g, M_PI / 2) << i << "," << j << " perturb " << perturb;
      }
    if (perturb == 0.0) {
      Real mid[2];
      Real g = max_angular_gap(nl, st, (ny - 1) * nx + nx / 2, re, mid);
      EXPECT_NEAR(g, M_PI, 1e-9);
      EXPECT_NEAR(mid[1], 1.0, 1e-9);
    }
  }
  // The flume case: a particle with five neighbours below (1.2-1.9 L0) and five beside it, at
  // most 0.6 L0 above it (from a failure dump of input/solitary_coarse.yaml, t = 1.66 s).
  const double L0 = 0.005, re = 2.1 * L0;
  const double rel[][2] = {{0, 0},        {-1.62, -1.04}, {-0.47, -1.23}, {0.57, -1.14}, {1.65, -0.93}, {-1.17, -1.63},
                           {1.2, 0.18},   {1.82, 0.21},   {0.6, 0.34},    {-0.42, 0.43}, {-1.49, 0.61}};
  Cluster c(rel, 11, L0, 0.1, 0.1, {}, Vec{0.0, 0.0}, Vec{0.2, 0.2});
  detect_free_surface(c.nl, c.st, 1.0 * L0, c.surf, c.normal);
  EXPECT_FALSE(c.surf[0]) << "the arc method calls it covered (why the gap criterion exists)";
  Real mid[2];
  EXPECT_GT(max_angular_gap(c.nl, c.st, 0, re, mid), M_PI / 2);
  EXPECT_GT(mid[1], 0.7);
}

// Voronoi density: exactly 1 inside a lattice and on its mirrored bed row; exactly 1/det F for
// an affine map F of the lattice (where the PND of the MPS kernel moves by percents: a 20 %
// stretch shifts it by 5.5 %); on a lattice perturbed by 0.3 L0 the cells of a block tile it,
// so the mean cell area of the interior equals L0^2 within the edge effect.
static std::vector<Real> voronoi_of(const ParticleStore& ps, const MirrorPlanes& planes, double L0,
                                    std::vector<Real>* pnd = nullptr) {
  const double re = 2.1 * L0;
  NeighborList nl;
  Stencils st;
  geometry(ps, planes, CellGrid(Vec{-0.1, -0.1}, Vec{0.4, 0.3}, re), re, nl, st);
  std::vector<Real> ratio;
  compute_voronoi_density(nl, st, L0, re, ratio);
  if (pnd) compute_pnd(nl, st, re, *pnd);
  return ratio;
}

TEST(VoronoiDensity, LatticeAffineMapsAndDisorder) {
  const int nx = 20, ny = 12;
  const double L0 = 0.01;
  {
    ParticleStore ps;
    test::fill_lattice(ps, nx, ny, L0, 0.0);
    MirrorPlanes planes;
    planes.add({Vec{0, 0}, Vec{0, 1}});
    const auto r = voronoi_of(ps, planes, L0);
    for (int j = 0; j < ny - 1; ++j)
      for (int i = 1; i < nx - 1; ++i) EXPECT_NEAR(r[j * nx + i], 1.0, 1e-12) << i << "," << j;
  }
  // Stretch 1.2 vertically, compress 1/1.2 horizontally (area kept), then a shear with an area
  // change: det F = 1.1 * 0.95.
  const double F[2][2][2] = {{{1 / 1.2, 0}, {0, 1.2}}, {{1.1, 0.15}, {0, 0.95}}};
  for (const auto& f : F) {
    ParticleStore ps;
    test::fill_lattice(ps, nx, ny, L0, 0.0);
    for (int k = 0; k < nx * ny; ++k) {
      Real* x = &ps.real(ps.pos)[2 * k];
      const Real a = x[0], b = x[1];
      x[0] = f[0][0] * a + f[0][1] * b;
      x[1] = f[1][0] * a + f[1][1] * b;
    }
    std::vector<Real> pnd;
    const auto r = voronoi_of(ps, MirrorPlanes{}, L0, &pnd);
    const double det = f[0][0] * f[1][1] - f[0][1] * f[1][0];
    for (int j = 3; j < ny - 3; ++j)
      for (int i = 3; i < nx - 3; ++i) EXPECT_NEAR(r[j * nx + i], 1.0 / det, 1e-12) << i << "," << j;
    if (det == 1.0) EXPECT_GT(std::fabs(pnd[6 * nx + 10] / lattice_pnd(L0, 2.1 * L0) - 1), 0.03);
  }
  {
    ParticleStore ps;
    test::fill_lattice(ps, 40, 30, L0, 0.3, 5);
    const auto r = voronoi_of(ps, MirrorPlanes{}, L0);
    double area = 0;
    int m = 0;
    for (int j = 3; j < 27; ++j)
      for (int i = 3; i < 37; ++i) {
        ASSERT_GT(r[j * 40 + i], 0.3);
        area += 1.0 / r[j * 40 + i];
        ++m;
      }
    EXPECT_NEAR(area / m, 1.0, 0.01);
  }
}
