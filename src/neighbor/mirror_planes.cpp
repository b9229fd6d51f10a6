#include "cpm/neighbor/mirror_planes.hpp"

#include <cmath>
#include <stdexcept>

namespace cpm {

int MirrorPlanes::add(const MirrorPlane& p) {
  if ((int)planes_.size() >= kMaxPlanes) throw std::runtime_error("too many mirror planes");
  MirrorPlane q = p;
  Real n = norm(q.normal);
  for (int d = 0; d < kDim; ++d) q.normal[d] /= n;
  planes_.push_back(q);
  return (int)planes_.size() - 1;
}

Real MirrorPlanes::distance(int b, const Real* x) const {
  const auto& p = planes_[b];
  Real s = 0;
  for (int d = 0; d < kDim; ++d) s += (x[d] - p.point[d]) * p.normal[d];
  return s;
}

void MirrorPlanes::reflect(ImageMask mask, const Real* x, Real* out) const {
  for (int d = 0; d < kDim; ++d) out[d] = x[d];
  for (int b = 0; b < (int)planes_.size(); ++b) {
    if (!(mask & (1u << b))) continue;
    Real dist = distance(b, out);
    for (int d = 0; d < kDim; ++d) out[d] -= 2 * dist * planes_[b].normal[d];
  }
}

void MirrorPlanes::candidate_masks(const Real* x, Real cutoff, std::vector<ImageMask>& out) const {
  out.clear();
  int near[kMaxPlanes];
  int nn = 0;
  for (int b = 0; b < (int)planes_.size(); ++b) {
    Real d = distance(b, x);
    if (d < cutoff && d > -cutoff) near[nn++] = b;
  }
  for (int a = 0; a < nn; ++a) out.push_back((ImageMask)(1u << near[a]));
  for (int a = 0; a < nn; ++a)
    for (int c = a + 1; c < nn; ++c) {
      Real cosang = dot(planes_[near[a]].normal, planes_[near[c]].normal);
      if (std::fabs(cosang) < 0.9) out.push_back((ImageMask)((1u << near[a]) | (1u << near[c])));
    }
}

}  // namespace cpm
