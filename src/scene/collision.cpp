// Particle collisions (Koshizuka's MPS collision model): two fluid particles closer than
// `distance` L0 that still approach each other lose the approaching part of their relative
// velocity, (1 + e)/2 of it each (e: restitution), and their positions follow the changed
// velocity for the half step it acts on (r^{k+1} = r^k + (v^k + v^{k+1}) dt / 2). It keeps
// surface particles, which have p = 0 and so feel no pressure between them, from running into
// each other. With contact_time > 0 the impulse is spread over the contact time instead of
// being given whole at every step (operators/particle_collision.hpp).
#include "cpm/operators/particle_collision.hpp"

#include "cpm/core/timer.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class Collision : public Part {
 public:
  Collision(Config& cfg, const PartContext&) {
    alpha_ = cfg.get_double("distance", 0.5, 0.05, 1.0);
    e_ = cfg.get_double("restitution", 0.2, 0.0, 1.0);
    tau_ = cfg.get_double("contact_time", 0.0, 0.0, 1.0);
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
    const Real dt = sim.dt();
    std::vector<Real> dv;
    const long hits = collision_impulses(ps.real(ps.pos), ps.real(ps.vel), ps.integer(ps.kind), sim.neighbors(),
                                         alpha_ * sim.params().L0, e_, collision_fraction(dt, tau_), dv);
    Real* v = ps.real(ps.vel);
    Real* x = ps.real(ps.pos);
    for (size_t k = 0; k < dv.size(); ++k) {
      v[k] += dv[k];
      x[k] += 0.5 * dt * dv[k];
    }
    long g = 0;
    MPI_Allreduce(&hits, &g, 1, MPI_LONG, MPI_SUM, sim.comm());
    total_ += g;
  }
  void save_state(Simulation&, PartState& s) const override { s["collisions"] = {(double)total_}; }
  void restore_state(Simulation&, const PartState& s) override {
    if (s.count("collisions")) total_ = (long)s.at("collisions").at(0);
  }
  void finish(Simulation&, Json& out) override {
    out.set("collisions", total_);
    out.set("contact_time", tau_);
  }

 private:
  Real alpha_ = 0.5, e_ = 0.2, tau_ = 0;
  long total_ = 0;
  PhaseId phase_ = 0;
};

std::unique_ptr<Part> make_collision(Config& c, const PartContext& x) { return std::make_unique<Collision>(c, x); }

}  // namespace cpm
