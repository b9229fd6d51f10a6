#include "cpm/bc/walls.hpp"

namespace cpm {

int Walls::add(const Spec& s) {
  specs_.push_back(s);
  motion_.push_back(nullptr);
  disp_.push_back(0);
  vel_.push_back(0);
  vel_start_.push_back(0);
  acc_.push_back(0);
  int b = planes_.add({s.point, s.normal});
  specs_.back().normal = planes_.plane(b).normal;
  return b;
}

void Walls::set_motion(int wall, std::shared_ptr<const WallMotion> m) { motion_[wall] = std::move(m); }

void Walls::set_time(double t) {
  for (int w = 0; w < size(); ++w) {
    if (!motion_[w]) continue;
    motion_[w]->state(t, disp_[w], vel_[w], acc_[w]);
    auto& p = planes_.plane(w);
    for (int d = 0; d < kDim; ++d) p.point[d] = specs_[w].point[d] + disp_[w] * p.normal[d];
  }
}

void Walls::image_velocity(ImageMask mask, const Real* u, Real* out) const {
  for (int d = 0; d < kDim; ++d) out[d] = u[d];
  for (int w = 0; w < size(); ++w) {
    if (!(mask & (1u << w))) continue;
    const Vec& n = planes_.plane(w).normal;
    if (specs_[w].no_slip) {
      for (int d = 0; d < kDim; ++d) out[d] = 2 * vel_[w] * n[d] - out[d];
    } else {
      Real un = 0;
      for (int d = 0; d < kDim; ++d) un += out[d] * n[d];
      un -= vel_[w];
      for (int d = 0; d < kDim; ++d) out[d] -= 2 * un * n[d];
    }
  }
}

void Walls::image_vstar(ImageMask mask, const Real* u_old, const Vec& g, Real dt, Real* out) const {
  for (int d = 0; d < kDim; ++d) out[d] = u_old[d];
  for (int w = 0; w < size(); ++w) {
    if (!(mask & (1u << w))) continue;
    const Vec& n = planes_.plane(w).normal;
    Real un = -vel_start_[w];
    for (int d = 0; d < kDim; ++d) un += out[d] * n[d];
    for (int d = 0; d < kDim; ++d) out[d] -= 2 * un * n[d];
  }
  for (int d = 0; d < kDim; ++d) out[d] += dt * g[d];
}

Real Walls::image_pressure_offset(ImageMask mask, const Real* x, Real rho, const Vec& g) const {
  Real y[kDim];
  for (int d = 0; d < kDim; ++d) y[d] = x[d];
  Real off = 0;
  for (int w = 0; w < size(); ++w) {
    if (!(mask & (1u << w))) continue;
    const Vec& n = planes_.plane(w).normal;
    Real dist = planes_.distance(w, y);
    Real gn = 0;
    for (int d = 0; d < kDim; ++d) gn += (g[d] - acc_[w] * n[d]) * n[d];
    off += -2 * dist * rho * gn;
    for (int d = 0; d < kDim; ++d) y[d] -= 2 * dist * n[d];
  }
  return off;
}

// Kinetic plus potential energy of one particle of mass m.
static Real particle_energy(const Real* x, const Real* v, Real m, const Vec& g) {
  Real e = 0;
  for (int d = 0; d < kDim; ++d) e += 0.5 * m * v[d] * v[d] - m * g[d] * x[d];
  return e;
}

int Walls::enforce(int n, Real* x, Real* v, Real min_dist, long& pushes, double* energy, Real m,
                   const Vec* g) const {
  int crossed = 0;
  for (int i = 0; i < n; ++i) {
    Real* xi = &x[(size_t)i * kDim];
    Real* vi = &v[(size_t)i * kDim];
    for (int w = 0; w < size(); ++w) {
      Real dist = planes_.distance(w, xi);
      if (dist >= min_dist) continue;
      if (dist < 0) ++crossed;
      ++pushes;
      const Vec& nrm = planes_.plane(w).normal;
      const Real e0 = energy ? particle_energy(xi, vi, m, *g) : 0.0;
      for (int d = 0; d < kDim; ++d) xi[d] += (min_dist - dist) * nrm[d];
      Real un = 0;
      for (int d = 0; d < kDim; ++d) un += vi[d] * nrm[d];
      if (un < vel_[w])
        for (int d = 0; d < kDim; ++d) vi[d] += (vel_[w] - un) * nrm[d];
      if (energy) energy[w] += particle_energy(xi, vi, m, *g) - e0;
    }
  }
  return crossed;
}

}  // namespace cpm
