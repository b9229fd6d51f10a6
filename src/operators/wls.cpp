#include "cpm/operators/wls.hpp"

#include <cmath>
#include <stdexcept>

namespace cpm {

Weight parse_weight(const std::string& s) {
  if (s == "one") return Weight::One;
  if (s == "quadratic") return Weight::Quadratic;
  if (s == "lsmps") return Weight::Lsmps;
  if (s == "mps") return Weight::Mps;
  throw std::invalid_argument("unknown weight " + s);
}

Real weight_value(Weight w, Real r, Real re) {
  if (r >= re) return 0;
  Real q = r / re;
  switch (w) {
    case Weight::One: return 1;
    case Weight::Quadratic: return 1 - q * q;
    case Weight::Lsmps: return (1 - q) * (1 - q);
    case Weight::Mps: return re / std::max(r, 1e-12 * re) - 1;
  }
  return 0;
}

namespace {
// The Cholesky solve for a size known when compiling (N > 0: the loops unroll; the WLS fits of
// every particle, twice per step with an implicit viscous term) or at run time (N = 0, n).
template <int N>
inline bool cholesky_solve_t(int n_rt, Real* A, Real* b, int nrhs, Real& cond) {
  const int n = N > 0 ? N : n_rt;
  Real pmax = 0, pmin = 1e300;
  for (int j = 0; j < n; ++j) {
    Real s = A[j * n + j];
    for (int k = 0; k < j; ++k) s -= A[j * n + k] * A[j * n + k];
    if (!(s > 0)) {
      cond = 1e300;
      return false;
    }
    Real d = std::sqrt(s);
    A[j * n + j] = d;
    pmax = std::max(pmax, d);
    pmin = std::min(pmin, d);
    for (int i = j + 1; i < n; ++i) {
      Real t = A[i * n + j];
      for (int k = 0; k < j; ++k) t -= A[i * n + k] * A[j * n + k];
      A[i * n + j] = t / d;
    }
  }
  cond = (pmax / pmin) * (pmax / pmin);
  for (int c = 0; c < nrhs; ++c) {
    Real* x = b + (size_t)c * n;
    for (int i = 0; i < n; ++i) {
      Real t = x[i];
      for (int k = 0; k < i; ++k) t -= A[i * n + k] * x[k];
      x[i] = t / A[i * n + i];
    }
    for (int i = n - 1; i >= 0; --i) {
      Real t = x[i];
      for (int k = i + 1; k < n; ++k) t -= A[k * n + i] * x[k];
      x[i] = t / A[i * n + i];
    }
  }
  return true;
}
}  // namespace

bool cholesky_solve(int n, Real* A, Real* b, int nrhs, Real& cond) {
  switch (n) {
    case kDim: return cholesky_solve_t<kDim>(n, A, b, nrhs, cond);
    case kDim + 1: return cholesky_solve_t<kDim + 1>(n, A, b, nrhs, cond);
    case kTaylor: return cholesky_solve_t<kTaylor>(n, A, b, nrhs, cond);
    default: return cholesky_solve_t<0>(n, A, b, nrhs, cond);
  }
}

void compute_geometry(const ParticleStore& ps, const NeighborList& nl, const MirrorPlanes& planes,
                      Real re, Stencils& st) {
  const long ne = nl.n_entries();
  st.dx.resize((size_t)ne * kDim);
  st.r.resize(ne);
  st.valid.resize(ne);
  const Real* x = ps.real(ps.pos);
  Real img[kDim];
  for (int i = 0; i < nl.n_local(); ++i) {
    const Real* xi = &x[(size_t)i * kDim];
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      const Real* xj = &x[(size_t)nl.index[e] * kDim];
      if (nl.mask[e]) {
        planes.reflect(nl.mask[e], xj, img);
        xj = img;
      }
      Real r2 = 0;
      for (int d = 0; d < kDim; ++d) {
        Real h = xj[d] - xi[d];
        st.dx[(size_t)e * kDim + d] = h;
        r2 += h * h;
      }
      st.r[e] = std::sqrt(r2);
      st.valid[e] = st.r[e] < re && st.r[e] > 0;
    }
  }
}

namespace {
// Second-order Taylor basis of the scaled offset.
inline void taylor_basis(const Real* h, Real* P) {
  if constexpr (kDim == 2) {
    P[0] = h[0];
    P[1] = h[1];
    P[2] = 0.5 * h[0] * h[0];
    P[3] = h[0] * h[1];
    P[4] = 0.5 * h[1] * h[1];
  } else {
    P[0] = h[0]; P[1] = h[1]; P[2] = h[2];
    P[3] = 0.5 * h[0] * h[0]; P[4] = 0.5 * h[1] * h[1]; P[5] = 0.5 * h[2] * h[2];
    P[6] = h[0] * h[1]; P[7] = h[0] * h[2]; P[8] = h[1] * h[2];
  }
}
// Indices of the pure second derivatives in the basis (their sum is the Laplacian).
constexpr int kLapIdx[3] = {kDim == 2 ? 2 : 3, kDim == 2 ? 4 : 4, kDim == 2 ? -1 : 5};
}  // namespace

// Per particle: M = sum_j w_j^2 P_j P_j^T (the second-order Taylor basis P of the scaled offset)
// and M1 its first-order (offset-only) block. The coefficients of neighbour j are linear
// functionals of M^-1 w_j^2 P_j: the gradient its first kDim components, the Laplacian the sum of
// the pure second derivatives. By the symmetry of M they are f^T M^-1 (w_j^2 P_j) = (M^-1 f)^T
// (w_j^2 P_j), so M^-1 is applied to the kDim + 1 functionals f once per particle (kDim for the
// first-order fit) and each neighbour costs kDim + 1 dot products, not a pair of triangular
// solves. M, its factor, its condition estimate and so the refusals are those of solving for
// every neighbour; the coefficients agree with that to round-off (test_wls).
void compute_wls(const NeighborList& nl, const WlsOptions& opt, Stencils& st) {
  const long ne = nl.n_entries();
  const int n = nl.n_local();
  st.grad.assign((size_t)ne * kDim, 0.0);
  st.lap.assign(ne, 0.0);
  st.grad1.assign((size_t)ne * kDim, 0.0);
  st.fallback.assign(n, 0);
  st.n_valid.assign(n, 0);
  st.n_fallback = 0;
  const Real s = opt.scale, inv_s = 1.0 / s, inv_s2 = inv_s * inv_s;
  constexpr int T = kTaylor;
  constexpr int NF = kDim + 1;  // functionals: d/dx_d (d < kDim), the Laplacian
  Real M[T * T], M1[kDim * kDim], h[kDim], P[T];
  Real G[NF * T], G1[kDim * kDim];  // columns M^-1 f, M1^-1 e_d
  std::vector<Real> wP;              // w_j^2 P_j for each valid neighbour (T each)
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < T * T; ++k) M[k] = 0;
    for (int k = 0; k < kDim * kDim; ++k) M1[k] = 0;
    int nv = 0;
    wP.resize((size_t)(nl.offset[i + 1] - nl.offset[i]) * T);
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      if (!st.valid[e]) continue;
      Real w = weight_value(opt.weight, st.r[e], opt.re);
      Real w2 = w * w;
      for (int d = 0; d < kDim; ++d) h[d] = st.dx[(size_t)e * kDim + d] * inv_s;
      taylor_basis(h, P);
      for (int a = 0; a < T; ++a)
        for (int b = 0; b <= a; ++b) M[a * T + b] += w2 * P[a] * P[b];
      for (int a = 0; a < kDim; ++a)
        for (int b = 0; b <= a; ++b) M1[a * kDim + b] += w2 * h[a] * h[b];
      Real* q = &wP[(size_t)nv * T];
      for (int a = 0; a < T; ++a) q[a] = P[a] * w2;
      ++nv;
    }
    st.n_valid[i] = nv;
    for (int a = 0; a < T; ++a)
      for (int b = a + 1; b < T; ++b) M[a * T + b] = M[b * T + a];
    for (int a = 0; a < kDim; ++a)
      for (int b = a + 1; b < kDim; ++b) M1[a * kDim + b] = M1[b * kDim + a];

    for (int k = 0; k < NF * T; ++k) G[k] = 0;
    for (int d = 0; d < kDim; ++d) G[d * T + d] = 1;
    for (int k = 0; k < kDim; ++k) G[kDim * T + kLapIdx[k]] = 1;
    for (int k = 0; k < kDim * kDim; ++k) G1[k] = 0;
    for (int d = 0; d < kDim; ++d) G1[d * kDim + d] = 1;
    Real cond = 0, cond1 = 0;
    bool ok2 = nv >= opt.min_neighbors && cholesky_solve_t<T>(T, M, G, NF, cond) && cond < opt.max_condition;
    // First order needs a neighbourhood that is not nearly one-sided in a line: at least
    // kDim + 1 neighbours and a well-conditioned 2x2 fit; else the particle moves ballistically.
    bool ok1 = nv >= kDim + 1 && cholesky_solve_t<kDim>(kDim, M1, G1, kDim, cond1) && cond1 < opt.max_condition_first;
    if (!ok2) {
      st.fallback[i] = 1;
      ++st.n_fallback;
    }
    int c = 0;
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      if (!st.valid[e]) continue;
      const Real* q = &wP[(size_t)c * T];
      Real* gr = &st.grad[(size_t)e * kDim];
      Real* g1 = &st.grad1[(size_t)e * kDim];
      if (ok1)
        for (int d = 0; d < kDim; ++d) {
          Real t = 0;
          for (int a = 0; a < kDim; ++a) t += G1[d * kDim + a] * q[a];  // q[a] = w^2 h_a
          g1[d] = t * inv_s;
        }
      if (ok2) {
        for (int d = 0; d < kDim; ++d) {
          Real t = 0;
          for (int a = 0; a < T; ++a) t += G[d * T + a] * q[a];
          gr[d] = t * inv_s;
        }
        Real l = 0;
        for (int a = 0; a < T; ++a) l += G[kDim * T + a] * q[a];
        st.lap[e] = l * inv_s2;
      } else {  // a refused second-order fit keeps the first-order gradient, no Laplacian
        for (int d = 0; d < kDim; ++d) gr[d] = g1[d];
      }
      ++c;
    }
  }
}

}  // namespace cpm
