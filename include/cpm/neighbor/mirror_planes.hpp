#pragma once
#include <cstdint>
#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// Geometry of mirror walls: straight planes, each a point and a unit normal into the fluid.
// A mirror (image) particle is never stored: it is a source particle plus a mask of planes to
// reflect it across (bit b = plane b), evaluated on the fly from the source's current position
// and the planes' current positions (a moving plane is the wavemaker's mirror axis). Corners get
// the double mirror (two bits). Not collective.
struct MirrorPlane {
  Vec point{};
  Vec normal{};
};

using ImageMask = std::uint8_t;
constexpr int kMaxPlanes = 8;

class MirrorPlanes {
 public:
  int add(const MirrorPlane& p);
  int size() const { return (int)planes_.size(); }
  MirrorPlane& plane(int b) { return planes_[b]; }
  const MirrorPlane& plane(int b) const { return planes_[b]; }

  Real distance(int b, const Real* x) const;
  // Image position of x under mask (reflections in increasing bit order).
  void reflect(ImageMask mask, const Real* x, Real* out) const;
  // Masks (non-zero) whose images may lie within cutoff of the fluid: each plane the point is
  // closer than cutoff to, and pairs of such planes that are not parallel (corners).
  void candidate_masks(const Real* x, Real cutoff, std::vector<ImageMask>& out) const;

 private:
  std::vector<MirrorPlane> planes_;
};

}  // namespace cpm
