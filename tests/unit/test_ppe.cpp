// The distributed linear system (COO assembly, GMRES + BoomerAMG under -ppe_): a 1D Poisson
// problem with a known solution, identical at 1 and 2 ranks to the solver tolerance.
#include <gtest/gtest.h>

#include <cmath>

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
