// Particle collisions (Koshizuka's MPS collision model): two fluid particles closer than
// `distance` L0 that still approach each other lose the approaching part of their relative
// velocity, (1 + e)/2 of it each (e: restitution), and their positions follow the changed
// velocity for the half step it acts on (r^{k+1} = r^k + (v^k + v^{k+1}) dt / 2). It keeps
// surface particles, which have p = 0 and so feel no pressure between them, from running into
// each other.
#include <cmath>

#include "cpm/core/timer.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Collision : public Part {
 public:
  Collision(Config& cfg, const PartContext&) {
    alpha_ = cfg.get_double("distance", 0.5, 0.05, 1.0);
    e_ = cfg.get_double("restitution", 0.2, 0.0, 1.0);
  }
  const char* name() const override { return "collision"; }
  unsigned setup(Simulation&) override {
    phase_ = register_phase("collision");
    return kPostPosition;
  }
  void post_position(Simulation& sim) override {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    sim.halo().update(ps, {ps.pos, ps.vel}, {}, sim.comm());
    const NeighborList& nl = sim.neighbors();
    const Real* x = ps.real(ps.pos);
    Real* v = ps.real(ps.vel);
    const std::int64_t* kind = ps.integer(ps.kind);
    const Real lim = alpha_ * sim.params().L0, dt = sim.dt();
    std::vector<Real> dv((size_t)ps.n_local() * kDim, 0.0);
    long hits = 0;
    for (int i = 0; i < ps.n_local(); ++i) {
      if (kind[i] != (int)Kind::Fluid) continue;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) {
        const int j = nl.index[e];
        if (nl.mask[e] || kind[j] != (int)Kind::Fluid) continue;
        Real r[kDim], r2 = 0, vr = 0;
        for (int d = 0; d < kDim; ++d) {
          r[d] = x[(size_t)j * kDim + d] - x[(size_t)i * kDim + d];
          r2 += r[d] * r[d];
        }
        if (r2 >= lim * lim || r2 <= 0) continue;
        const Real rn = std::sqrt(r2);
        for (int d = 0; d < kDim; ++d) vr += (v[(size_t)j * kDim + d] - v[(size_t)i * kDim + d]) * r[d] / rn;
        if (vr >= 0) continue;  // already separating
        ++hits;
        for (int d = 0; d < kDim; ++d) dv[(size_t)i * kDim + d] += 0.5 * (1 + e_) * vr * r[d] / rn;
      }
    }
    Real* xw = ps.real(ps.pos);
    for (int i = 0; i < ps.n_local(); ++i)
      for (int d = 0; d < kDim; ++d) {
        v[(size_t)i * kDim + d] += dv[(size_t)i * kDim + d];
        xw[(size_t)i * kDim + d] += 0.5 * dt * dv[(size_t)i * kDim + d];
      }
    long g = 0;
    MPI_Allreduce(&hits, &g, 1, MPI_LONG, MPI_SUM, sim.comm());
    total_ += g;
  }
  void save_state(Simulation&, PartState& s) const override { s["collisions"] = {(double)total_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("collisions")) total_ = (long)s.at("collisions").at(0);
  }
  void finish(Simulation&, Json& out) override { out.set("collisions", total_); }

 private:
  Real alpha_ = 0.5, e_ = 0.2;
  long total_ = 0;
  PhaseId phase_ = 0;
};

std::unique_ptr<Part> make_collision(Config& c, const PartContext& x) { return std::make_unique<Collision>(c, x); }

}  // namespace cpm
