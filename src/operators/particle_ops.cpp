#include "cpm/operators/particle_ops.hpp"

#include <algorithm>
#include <cmath>

namespace cpm {

void compute_pnd(const NeighborList& nl, const Stencils& st, Real re, std::vector<Real>& pnd) {
  pnd.assign(nl.n_local(), 0.0);
  for (int i = 0; i < nl.n_local(); ++i) {
    Real s = 0;
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e)
      if (st.valid[e]) s += pnd_kernel(st.r[e], re);
    pnd[i] = s;
  }
}

void compute_voronoi_density(const NeighborList& nl, const Stencils& st, Real L0, Real re,
                             std::vector<Real>& ratio) {
  static_assert(kDim == 2, "Voronoi density implemented for 2D");
  const int n = nl.n_local();
  ratio.assign(n, 0.0);
  const Real a0 = L0 * L0;
  // Cell polygon (counter-clockwise), clipped by the half-plane x.d <= |d|^2 / 2 of each
  // neighbour d = x_j - x_i (Sutherland-Hodgman). Two buffers, swapped per neighbour.
  std::vector<Real> poly, next;
  for (int i = 0; i < n; ++i) {
    poly = {-re, -re, re, -re, re, re, -re, re};
    for (int e = nl.offset[i]; e < nl.offset[i + 1] && !poly.empty(); ++e) {
      if (!st.valid[e]) continue;
      const Real dx = st.dx[(size_t)e * kDim], dy = st.dx[(size_t)e * kDim + 1];
      const Real c = 0.5 * (dx * dx + dy * dy);
      if (c <= 0) continue;
      next.clear();
      const size_t m = poly.size() / 2;
      for (size_t k = 0; k < m; ++k) {
        const Real ax = poly[2 * k], ay = poly[2 * k + 1];
        const Real bx = poly[2 * ((k + 1) % m)], by = poly[2 * ((k + 1) % m) + 1];
        const Real fa = ax * dx + ay * dy - c, fb = bx * dx + by * dy - c;
        if (fa <= 0) { next.push_back(ax); next.push_back(ay); }
        if ((fa < 0 && fb > 0) || (fa > 0 && fb < 0)) {
          const Real s = fa / (fa - fb);
          next.push_back(ax + s * (bx - ax));
          next.push_back(ay + s * (by - ay));
        }
      }
      poly.swap(next);
    }
    Real area = 0;
    const size_t m = poly.size() / 2;
    for (size_t k = 0; k < m; ++k)
      area += poly[2 * k] * poly[2 * ((k + 1) % m) + 1] - poly[2 * ((k + 1) % m)] * poly[2 * k + 1];
    area *= 0.5;
    ratio[i] = area > 0 ? a0 / area : 0.0;
  }
}

Real lattice_moment(Real L0, Real re, int power) {
  const int m = (int)std::ceil(re / L0) + 1;
  Real s = 0;
  static_assert(kDim == 2 || kDim == 3, "lattice sums for 2D and 3D");
  const int zl = kDim == 3 ? -m : 0, zh = kDim == 3 ? m : 0;
  for (int a = -m; a <= m; ++a)
    for (int b = -m; b <= m; ++b)
      for (int c = zl; c <= zh; ++c) {
        if (a == 0 && b == 0 && c == 0) continue;
        Real r = L0 * std::sqrt((Real)(a * a + b * b + c * c));
        if (r < re) s += std::pow(r, power) * pnd_kernel(r, re);
      }
  return s;
}

Real lattice_pnd(Real L0, Real re) { return lattice_moment(L0, re, 0); }

void detect_free_surface(const NeighborList& nl, const Stencils& st, Real s,
                         std::vector<char>& surface, std::vector<Real>& normal, Real min_gap,
                         const ArcWalls* walls) {
  static_assert(kDim == 2, "arc method implemented for 2D; 3D needs spherical caps");
  const int n = nl.n_local();
  surface.assign(n, 0);
  normal.assign((size_t)n * kDim, 0.0);
  const Real two_pi = 2 * M_PI, tol = 1e-9;
  std::vector<std::pair<Real, Real>> iv;
  // The covered arc [th - ph, th + ph], as one or two intervals within [0, 2 pi).
  auto add_arc = [&iv, two_pi](Real th, Real ph) {
    Real a = th - ph;
    a -= two_pi * std::floor(a / two_pi);
    const Real b = a + 2 * ph;
    if (b > two_pi) {
      iv.push_back({a, two_pi});
      iv.push_back({0, b - two_pi});
    } else {
      iv.push_back({a, b});
    }
  };
  for (int i = 0; i < n; ++i) {
    iv.clear();
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      Real d = st.r[e];
      if (!(d < 2 * s) || d <= 0) continue;
      add_arc(std::atan2(st.dx[(size_t)e * kDim + 1], st.dx[(size_t)e * kDim]), std::acos(d / (2 * s)));
    }
    if (walls && walls->planes && walls->skin > 0) {
      const MirrorPlanes& pl = *walls->planes;
      for (int w = 0; w < pl.size(); ++w) {
        Real c = (pl.distance(w, walls->x + (size_t)i * kDim) - walls->skin) / s;
        if (c >= 1) continue;
        const Vec& nw = pl.plane(w).normal;
        add_arc(std::atan2(-nw[1], -nw[0]), std::acos(std::max<Real>(-1, c)));
      }
    }
    if (iv.empty()) {
      surface[i] = 1;
      normal[(size_t)i * kDim + 1] = 1;  // isolated: no direction is better than up
      continue;
    }
    std::sort(iv.begin(), iv.end());
    // Walk the merged cover and record the largest gap, including the wrap-around one.
    Real best = 0, best_mid = 0, end = iv[0].second;
    for (size_t k = 1; k < iv.size(); ++k) {
      if (iv[k].first > end + tol) {
        Real gap = iv[k].first - end;
        if (gap > best) {
          best = gap;
          best_mid = end + 0.5 * gap;
        }
      }
      end = std::max(end, iv[k].second);
    }
    Real wrap = iv[0].first + two_pi - end;
    if (wrap > tol && wrap > best) {
      best = wrap;
      best_mid = end + 0.5 * wrap;
    }
    if (best > tol && best > min_gap) {
      surface[i] = 1;
      normal[(size_t)i * kDim] = std::cos(best_mid);
      normal[(size_t)i * kDim + 1] = std::sin(best_mid);
    }
  }
}

Real max_angular_gap(const NeighborList& nl, const Stencils& st, int i, Real r, Real* mid) {
  thread_local std::vector<Real> ang;
  ang.clear();
  for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e)
    if (st.r[e] > 0 && st.r[e] < r) ang.push_back(std::atan2(st.dx[(size_t)e * kDim + 1], st.dx[(size_t)e * kDim]));
  if (ang.empty()) {
    if (mid) mid[0] = 0, mid[1] = 1;  // isolated: up
    return 2 * M_PI;
  }
  std::sort(ang.begin(), ang.end());
  Real gap = ang.front() + 2 * M_PI - ang.back(), at = ang.back() + 0.5 * gap;
  for (size_t k = 1; k < ang.size(); ++k)
    if (ang[k] - ang[k - 1] > gap) {
      gap = ang[k] - ang[k - 1];
      at = ang[k - 1] + 0.5 * gap;
    }
  if (mid) mid[0] = std::cos(at), mid[1] = std::sin(at);
  return gap;
}

Real divergence_at(const NeighborList& nl, const Stencils& st, int i, const Real* u_entry,
                   const Real* u_i) {
  Real s = 0;
  for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
    if (!st.valid[e]) continue;
    for (int d = 0; d < kDim; ++d)
      s += st.grad[(size_t)e * kDim + d] * (u_entry[(size_t)e * kDim + d] - u_i[d]);
  }
  return s;
}

void compute_vorticity(const ParticleStore& ps, const NeighborList& nl, const Stencils& st,
                       std::vector<Real>& w) {
  static_assert(kDim == 2, "vorticity as a scalar is 2D");
  const Real* v = ps.real(ps.vel);
  w.assign(nl.n_local(), 0.0);
  for (int i = 0; i < nl.n_local(); ++i) {
    Real s = 0;
    for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
      if (!st.valid[e] || nl.mask[e]) continue;
      const int j = nl.index[e];
      s += st.grad[(size_t)e * kDim] * (v[(size_t)j * kDim + 1] - v[(size_t)i * kDim + 1]) -
           st.grad[(size_t)e * kDim + 1] * (v[(size_t)j * kDim] - v[(size_t)i * kDim]);
    }
    w[i] = s;
  }
}

}  // namespace cpm
