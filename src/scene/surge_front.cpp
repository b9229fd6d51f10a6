// Dam-break surge front (numerics reference, Section 9; Martin & Moyce 1952). The front is that
// of the connected water: max x over fluid particles with at least `min_neighbors` real
// neighbours within r_e, plus L0/2. Z = x_front / a against T = t sqrt(2 g / a). At the end it
// compares with a reference (T, Z) table for T <= t_max: the plain mean relative error, the best
// time shift dT (reference time T matched by the run at T - dT) and the error after it.
#include <cmath>
#include <fstream>
#include <sstream>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/scene/parts.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

class SurgeFront : public Part {
 public:
  SurgeFront(Config& cfg, const PartContext& ctx) : out_dir_(ctx.run.output_dir) {
    a_ = cfg.require_double("column_width", 1e-6, 1e3);
    x0_ = cfg.get_double("origin", 0.0);
    t_max_ = cfg.get_double("T_max", 3.0, 0.1, 100.0);
    T_probe_ = cfg.get_double("T_probe", 2.5, 0.0, 100.0);
    min_nb_ = (int)cfg.get_int("min_neighbors", 3, 0, 100);
    std::string ref = cfg.get_string("reference", "");
    if (!ref.empty()) {
      std::string path = ref;
      if (!ref.empty() && ref[0] != '/' && !ctx.input_dir.empty()) path = ctx.input_dir + "/" + ref;
      std::string text;  // read on rank 0 and broadcast: every rank fails together or none
      if (!read_shared_text(path, ctx.comm, text)) cfg.fail("reference", "cannot open reference file '" + path + "'");
      std::istringstream in(text);
      std::string line;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ss(line);
        double T, Z;
        char comma;
        if (ss >> T >> comma >> Z) ref_.push_back({T, Z});
      }
      if (ref_.empty()) cfg.fail("reference", "no (T, Z) rows in '" + path + "'");
    }
  }
  const char* name() const override { return "surge_front"; }
  unsigned setup(Simulation& sim) override {
    g_ = norm(sim.params().gravity);
    return kPostStep;
  }
  void save_state(Simulation&, PartState& s) const override {
    std::vector<double> flat;
    for (auto [T, Z] : series_) flat.insert(flat.end(), {T, Z});
    s["series"] = flat;
  }
  void restore_state(Simulation&, const PartState& s) override {
    if (!s.count("series")) return;
    const auto& f = s.at("series");
    series_.clear();
    for (size_t k = 0; k + 1 < f.size(); k += 2) series_.push_back({f[k], f[k + 1]});
  }
  void post_step(Simulation& sim) override {
    if (sim.step_count() == 0) return;
    const ParticleStore& ps = sim.particles();
    const NeighborList& nl = sim.neighbors();
    const Stencils& st = sim.stencils();
    const Real* x = ps.real(ps.pos);
    Real front = -1e300;
    const std::int64_t* kind = ps.integer(ps.kind);
    for (int i = 0; i < ps.n_local(); ++i) {
      if (kind[i] != (int)Kind::Fluid) continue;
      int real_nb = 0;
      for (int e = nl.offset[i]; e < nl.offset[i + 1]; ++e) real_nb += st.valid[e] && nl.mask[e] == 0;
      if (real_nb >= min_nb_) front = std::max(front, x[(size_t)i * kDim]);
    }
    Real g;
    MPI_Allreduce(&front, &g, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
    const Real T = sim.time() * std::sqrt(2 * g_ / a_);
    const Real Z = (g + 0.5 * sim.params().L0 - x0_) / a_;
    series_.push_back({T, Z});
  }
  // Z of the run at time T, linear interpolation (NaN outside the run).
  double z_at(double T) const {
    if (series_.empty() || T < series_.front().first || T > series_.back().first) return NAN;
    size_t k = 1;
    while (k < series_.size() && series_[k].first < T) ++k;
    if (k == series_.size()) return series_.back().second;
    auto [t0, z0] = series_[k - 1];
    auto [t1, z1] = series_[k];
    return t1 > t0 ? z0 + (z1 - z0) * (T - t0) / (t1 - t0) : z1;
  }
  double mean_error(double shift) const {
    double s = 0;
    int n = 0;
    for (auto [T, Z] : ref_) {
      if (T > t_max_) continue;
      double z = z_at(T - shift);
      if (std::isnan(z)) return NAN;
      s += std::fabs(z - Z) / Z;
      ++n;
    }
    return n ? s / n : NAN;
  }
  void finish(Simulation& sim, Json& out) override {
    int rank;
    MPI_Comm_rank(sim.comm(), &rank);
    if (rank == 0) {
      std::ofstream f(out_dir_ + "/front.csv");
      f << "# dam-break surge front: T = t sqrt(2g/a), Z = (x_front - origin)/a\nT,Z\n";
      for (auto [T, Z] : series_) f << T << "," << Z << "\n";
    }
    out.set("column_width", a_);
    out.set("Z_at_T_probe", z_at(T_probe_));
    out.set("T_probe", T_probe_);
    if (!ref_.empty()) {
      double plain = mean_error(0), best = plain, best_shift = 0;
      for (double s = 0.0; s <= 1.0 + 1e-9; s += 0.0025) {
        double e = mean_error(s);
        if (!std::isnan(e) && (std::isnan(best) || e < best)) {
          best = e;
          best_shift = s;
        }
      }
      out.set("error_plain", plain);
      out.set("best_shift_T", best_shift);
      out.set("error_shifted", best);
      log_info("cpm: surge front vs reference (T <= %g): plain error %.2f %%, best shift dT = %.3f, "
               "error after shift %.2f %%, Z(T=%g) = %.4f",
               t_max_, 100 * plain, best_shift, 100 * best, T_probe_, z_at(T_probe_));
    }
  }

 private:
  std::string out_dir_;
  Real a_ = 0, x0_ = 0, t_max_ = 3, T_probe_ = 2.5, g_ = 9.81;
  int min_nb_ = 3;
  std::vector<std::pair<double, double>> ref_, series_;
};

std::unique_ptr<Part> make_surge_front(Config& c, const PartContext& x) { return std::make_unique<SurgeFront>(c, x); }

}  // namespace cpm
