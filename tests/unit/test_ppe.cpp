// The distributed linear system (CSR assembly on its own arrays, or PETSc's COO; GMRES +
// BoomerAMG under -ppe_): a 1D Poisson problem with a known solution, identical at 1 and 2 ranks
// to the solver tolerance; the CSR and COO assemblies of a scrambled pattern with duplicates and
// off-rank columns give the same solutions, also after new values on the same pattern, some of
// them exactly 0 (entries the CSR matrix leaves out until a value lands on them).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "cpm/ppe/linear_system.hpp"

using namespace cpm;

TEST(LinearSystem, PoissonWithKnownSolution) {
  int rank, size;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int N = 400;
  int lo = rank * N / size, hi = (rank + 1) * N / size;
  LinearSystem ls(MPI_COMM_WORLD, "ppe_", {{"ksp_rtol", "1e-12"}});
  std::vector<std::int64_t> r, c;
  for (int i = lo; i < hi; ++i)
    for (int j = i - 1; j <= i + 1; ++j)
      if (j >= 0 && j < N) {
        r.push_back(i);
        c.push_back(j);
      }
  // Duplicate entries are summed: add the diagonal twice.
  for (int i = lo; i < hi; ++i) {
    r.push_back(i);
    c.push_back(i);
  }
  ls.set_pattern(hi - lo, r, c);
  std::vector<double> vals, rhs(hi - lo), x(hi - lo, 0.0);
  const double h = 1.0 / (N + 1);
  for (size_t k = 0; k < r.size(); ++k) vals.push_back(r[k] == c[k] ? 1.0 : -1.0);
  // Exact u = sin(pi x): -u'' = pi^2 sin(pi x); discrete rhs from the exact discrete operator.
  for (int i = lo; i < hi; ++i) {
    auto u = [&](int k) { return (k < 0 || k >= N) ? 0.0 : std::sin(M_PI * (k + 1) * h); };
    rhs[i - lo] = 2 * u(i) - u(i - 1) - u(i + 1);
  }
  ls.set_values(vals, rhs);
  SolveInfo info = ls.solve(x);
  EXPECT_TRUE(info.converged()) << info.reason_text;
  for (int i = lo; i < hi; ++i) EXPECT_NEAR(x[i - lo], std::sin(M_PI * (i + 1) * h), 1e-8);
  bool is_hypre = false;
  for (auto& o : ls.options()) is_hypre = is_hypre || (o.first == "pc_type" && o.second == "hypre");
  EXPECT_TRUE(is_hypre);
}

namespace {
// A diagonally dominant system of 300 rows per rank: each row has its diagonal (given twice),
// up to 12 further columns anywhere in the matrix (so on other ranks too), some given twice, the
// entries in a scrambled order. Values from `seed`; a[k] are the pattern's values.
struct RandomSystem {
  int n = 300;
  std::int64_t lo = 0, N = 0;
  std::vector<std::int64_t> rows, cols;
  RandomSystem() {
    int rank, size;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    lo = (std::int64_t)rank * n;
    N = (std::int64_t)size * n;
    std::mt19937 gen(1234 + rank);
    std::uniform_int_distribution<std::int64_t> col(0, N - 1);
    std::uniform_int_distribution<int> count(0, 12);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 2; ++d) {
        rows.push_back(lo + i);
        cols.push_back(lo + i);
      }
      const int m = i % 50 == 0 ? 0 : count(gen);  // some rows hold the diagonal alone
      for (int k = 0; k < m; ++k) {
        const std::int64_t c = col(gen);
        rows.push_back(lo + i);
        cols.push_back(c);
        if (k % 4 == 0) {  // a duplicate
          rows.push_back(lo + i);
          cols.push_back(c);
        }
      }
    }
    std::vector<size_t> perm(rows.size());
    for (size_t k = 0; k < perm.size(); ++k) perm[k] = k;
    std::shuffle(perm.begin(), perm.end(), gen);
    std::vector<std::int64_t> r2(rows.size()), c2(rows.size());
    for (size_t k = 0; k < perm.size(); ++k) {
      r2[k] = rows[perm[k]];
      c2[k] = cols[perm[k]];
    }
    rows.swap(r2);
    cols.swap(c2);
  }
  // Values: off-diagonal in [-1, 1], the diagonal entries (1 + the sum of |off-diagonal|) / 2 each (given twice).
  std::vector<double> values(unsigned seed) const {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> v(rows.size());
    std::vector<double> off(n, 0.0);
    for (size_t k = 0; k < rows.size(); ++k)
      if (rows[k] != cols[k]) {
        v[k] = seed % 2 == 1 && k % 3 == 0 ? 0.0 : u(gen);  // odd seeds: a third of them exactly 0
        off[rows[k] - lo] += std::abs(v[k]);
      }
    for (size_t k = 0; k < rows.size(); ++k)
      if (rows[k] == cols[k]) v[k] = 0.5 * (1.0 + off[rows[k] - lo]);
    return v;
  }
  std::vector<double> rhs(unsigned seed) const {
    std::vector<double> b(n);
    for (int i = 0; i < n; ++i) b[i] = std::sin(0.37 * (double)(lo + i) + seed);
    return b;
  }
};
}  // namespace

TEST(LinearSystem, CsrAndCooAssembleTheSameMatrix) {
  RandomSystem sys;
  const std::vector<std::pair<std::string, std::string>> krylov = {{"ksp_rtol", "1e-13"}, {"pc_type", "jacobi"}};
  auto coo_opts = krylov;
  coo_opts.push_back({"cpm_assembly", "coo"});
  LinearSystem csr(MPI_COMM_WORLD, "csrtest_", krylov), coo(MPI_COMM_WORLD, "cootest_", coo_opts);
  // Gathered mode (rank 0 alone, rows renumbered by key: here in reverse) on the CSR path too.
  LinearSystem gathered(MPI_COMM_WORLD, "gathertest_", krylov, true);
  std::vector<std::int64_t> keys(sys.n);
  for (int i = 0; i < sys.n; ++i) keys[i] = sys.N - 1 - (sys.lo + i);
  gathered.set_row_keys(keys);
  csr.set_pattern(sys.n, sys.rows, sys.cols);
  coo.set_pattern(sys.n, sys.rows, sys.cols);
  gathered.set_pattern(sys.n, sys.rows, sys.cols);
  // New values on the same pattern: seed 1 leaves a third of the off-diagonal entries at 0 (the
  // CSR matrix is made without them), seed 2 puts values on them (the matrix is made anew), seed 3
  // zeros them again (kept as zeros).
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<double> v = sys.values(seed), b = sys.rhs(seed);
    csr.set_values(v, b);
    coo.set_values(v, b);
    gathered.set_values(v, b);
    std::vector<double> x1(sys.n, 0.0), x2(sys.n, 0.0), x3(sys.n, 0.0);
    ASSERT_TRUE(csr.solve(x1).converged());
    ASSERT_TRUE(coo.solve(x2).converged());
    ASSERT_TRUE(gathered.solve(x3).converged());
    double diff = 0, norm = 0;
    for (int i = 0; i < sys.n; ++i) {
      diff = std::max({diff, std::abs(x1[i] - x2[i]), std::abs(x3[i] - x2[i])});
      norm = std::max(norm, std::abs(x2[i]));
    }
    EXPECT_GT(norm, 1e-3);
    EXPECT_LT(diff, 1e-10 * norm) << "values " << seed;
  }
}

// New values on the same pattern must set the preconditioner up again: with preonly + Jacobi
// the solution is b_i / A_ii of the current values, the diagonal summed from its two entries.
TEST(LinearSystem, NewValuesReachThePreconditioner) {
  RandomSystem sys;
  for (const char* assembly : {"csr", "coo"}) {
    LinearSystem ls(MPI_COMM_WORLD, std::string("pre") + assembly + "_",
                    {{"ksp_type", "preonly"}, {"ksp_initial_guess_nonzero", "false"}, {"pc_type", "jacobi"}, {"cpm_assembly", assembly}});
    ls.set_pattern(sys.n, sys.rows, sys.cols);
    for (unsigned seed : {3u, 4u}) {
      const std::vector<double> v = sys.values(seed), b = sys.rhs(seed);
      std::vector<double> diag(sys.n, 0.0), x(sys.n, 0.0);
      for (size_t k = 0; k < v.size(); ++k)
        if (sys.rows[k] == sys.cols[k]) diag[sys.rows[k] - sys.lo] += v[k];
      ls.set_values(v, b);
      ls.solve(x);
      for (int i = 0; i < sys.n; ++i) ASSERT_NEAR(x[i], b[i] / diag[i], 1e-14) << assembly << " values " << seed;
    }
  }
}
