// Submerged structures as fixed particles (Ren et al. 2019): rectangles filled with a lattice of
// fixed particles at the fluid spacing. Their pressure comes from the PPE rows of the fixed
// particles (the Neumann condition dp/dn = rho g.n, see Simulation::fixed_row); here the
// geometry, which face each fixed particle stands for (Part::hides), and a guard that counts (and
// puts back out) any fluid particle found inside.
#include <cmath>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Structures : public Part {
 public:
  struct Rect {
    std::string name;
    Vec lo, hi;
    // open[2 d] / open[2 d + 1]: the face at lo[d] / hi[d] can meet fluid (it does not lie on a
    // wall, like a block's base on the bed).
    bool open[2 * kDim] = {true, true, true, true};  // (kDim = 2)
  };
  Structures(Config& cfg, const PartContext&) {
    // [L0]; negative: cpm.wall_min_distance (the walls' push-back distance).
    min_dist_l0_ = cfg.has("min_distance") ? cfg.get_double("min_distance", 0.25, 0.0, 0.5) : -1;
    for (auto& r : cfg.child_list("blocks")) {
      Rect q;
      q.name = r.get_string("name", "structure");
      Real x = r.require_double("x"), w = r.require_double("width", 1e-6), ht = r.require_double("height", 1e-6);
      Real base = r.get_double("base", 0.0);
      q.lo = {x, base};
      q.hi = {x + w, base + ht};
      r.finish();
      rects_.push_back(q);
    }
    if (rects_.empty()) cfg.fail("blocks", "is required: a list of {x, width, height, base} rectangles");
  }
  const char* name() const override { return "structures"; }
  bool excludes_fluid(const Real* x) const override {
    for (auto& r : rects_)
      if (inside(r, x, 0)) return true;
    return false;
  }
  void fixed_particles(const StepParams& p, std::vector<Real>& xy) const override {
    for (auto& r : rects_) {
      int nx = std::max(1, (int)std::lround((r.hi[0] - r.lo[0]) / p.L0));
      int ny = std::max(1, (int)std::lround((r.hi[1] - r.lo[1]) / p.L0));
      Real dx = (r.hi[0] - r.lo[0]) / nx, dy = (r.hi[1] - r.lo[1]) / ny;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          xy.push_back(r.lo[0] + (i + 0.5) * dx);
          xy.push_back(r.lo[1] + (j + 0.5) * dy);
        }
    }
  }
  // A fixed particle stands for the open faces nearest to it (two at a corner); it is hidden from
  // a particle that is in front of none of them. So the fluid on one side of a thin block (the
  // base-case breakwater is 2 L0 wide at L0 = 0.01 m) never sees the pressure of the other side,
  // neither directly nor through the fixed particles' own rows.
  bool hides(const Real* xf, const Real* xo) const override {
    for (auto& r : rects_) {
      if (!inside(r, xf, 0)) continue;
      Real dist[2 * kDim], dmin = 1e300;
      for (int d = 0; d < kDim; ++d) {
        dist[2 * d] = xf[d] - r.lo[d];
        dist[2 * d + 1] = r.hi[d] - xf[d];
      }
      for (int f = 0; f < 2 * kDim; ++f)
        if (r.open[f]) dmin = std::min(dmin, dist[f]);
      for (int f = 0; f < 2 * kDim; ++f) {
        if (!r.open[f] || dist[f] > dmin + 1e-3 * tie_) continue;
        const int d = f / 2;
        if (f % 2 == 0 ? xo[d] < r.lo[d] : xo[d] > r.hi[d]) return false;
      }
      return true;
    }
    return false;
  }
  unsigned setup(Simulation& sim) override {
    phase_ = register_phase("structure");
    min_dist_ = min_dist_l0_ < 0 ? sim.params().wall_min_distance : min_dist_l0_ * sim.params().L0;
    tie_ = sim.params().L0;
    for (auto& r : rects_) {
      const Real thin = 2 * sim.params().L0 * (1 - 1e-9);
      if ((r.hi[0] - r.lo[0]) < thin || (r.hi[1] - r.lo[1]) < thin)
        throw InputError("structure '" + r.name + "' is thinner than two particle spacings: refine particles.spacing");
      // A face on a wall plane (normal along the face's, the face's centre on the plane) is closed.
      const MirrorPlanes& pl = sim.walls().planes();
      for (int f = 0; f < 2 * kDim; ++f) {
        const int d = f / 2;
        Vec c;
        for (int q = 0; q < kDim; ++q) c[q] = 0.5 * (r.lo[q] + r.hi[q]);
        c[d] = f % 2 == 0 ? r.lo[d] : r.hi[d];
        for (int b = 0; b < pl.size(); ++b) {
          const MirrorPlane& m = pl.plane(b);
          if (std::fabs(m.normal[d]) < 1 - 1e-9) continue;
          if (std::fabs(pl.distance(b, c.data())) < 1e-3 * tie_) r.open[f] = false;
        }
      }
    }
    bool collision = false;
    for (auto& n : sim.part_names()) collision = collision || n == "collision";
    if (!collision)
      log_info("cpm: warning: parts.structures without parts.collision: particles squeezed at a block's toes can "
               "be shot out (a gentle solitary wave over a block at 5 mm failed at t = 1.10-1.55 s without it "
               "and completed with it; docs/input.md, parts.structures)");
    return kPostPosition | kHidesFixed;
  }
  // Fluid particles found inside a rectangle are counted and moved to min_dist outside the
  // nearest face, their normal velocity into the face removed.
  void post_position(Simulation& sim) override {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    Real* x = ps.real(ps.pos);
    Real* v = ps.real(ps.vel);
    const std::int64_t* kind = ps.integer(ps.kind);
    long entered = 0;
    for (int i = 0; i < ps.n_local(); ++i) {
      if (kind[i] != (int)Kind::Fluid) continue;
      Real* xi = &x[(size_t)i * kDim];
      for (auto& r : rects_) {
        if (!inside(r, xi, min_dist_)) continue;
        if (inside(r, xi, 0)) ++entered;
        // Nearest face of the rectangle grown by min_dist.
        Real best = 1e300;
        int bd = 0, bs = 0;
        for (int d = 0; d < kDim; ++d) {
          Real lo = xi[d] - (r.lo[d] - min_dist_), hi = (r.hi[d] + min_dist_) - xi[d];
          if (lo < best) { best = lo; bd = d; bs = -1; }
          if (hi < best) { best = hi; bd = d; bs = +1; }
        }
        xi[bd] = bs < 0 ? r.lo[bd] - min_dist_ : r.hi[bd] + min_dist_;
        Real& vn = v[(size_t)i * kDim + bd];
        if (vn * bs < 0) vn = 0;
      }
    }
    long g = 0;
    MPI_Allreduce(&entered, &g, 1, MPI_LONG, MPI_SUM, sim.comm());
    entered_ += g;
    if (g > 0 && !warned_) {
      log_info("cpm: warning: %ld fluid particle(s) entered a structure at t = %.4f s (put back out; counted in summary)", g, sim.time());
      warned_ = true;
    }
  }
  void save_state(Simulation&, PartState& s) const override { s["entered"] = {(double)entered_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("entered")) entered_ = (long)s.at("entered").at(0);
  }
  void finish(Simulation&, Json& out) override {
    out.set("particles_entered", entered_);
    std::vector<std::string> names;
    for (auto& r : rects_) names.push_back(r.name);
    out.set("blocks", names);
  }

 private:
  std::vector<Rect> rects_;
  Real min_dist_ = 0, tie_ = 1, min_dist_l0_ = -1;
  long entered_ = 0;
  bool warned_ = false;
  PhaseId phase_ = 0;
  static bool inside(const Rect& r, const Real* x, Real grow) {
    for (int d = 0; d < kDim; ++d)
      if (x[d] <= r.lo[d] - grow || x[d] >= r.hi[d] + grow) return false;
    return true;
  }
};

std::unique_ptr<Part> make_structures(Config& c, const PartContext& x) { return std::make_unique<Structures>(c, x); }

}  // namespace cpm
