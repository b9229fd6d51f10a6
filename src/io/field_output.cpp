// Field output: DIR/fields/fields_NNNNN.h5 (collective parallel HDF5, each rank its slab of the
// global datasets) at an interval of simulation time, and DIR/fields.xdmf, one temporal
// collection of Polyvertex grids that ParaView opens as a time series. Vectors are stored with
// three components (z = 0) as ParaView expects.
#include <algorithm>
#include <map>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cpm/core/error.hpp"
#include "cpm/core/timer.hpp"
#include "cpm/core/series_file.hpp"
#include "cpm/io/h5file.hpp"
#include "cpm/io/outputs.hpp"
#include "cpm/stepper/simulation.hpp"

namespace cpm {

namespace {
const std::vector<std::string> kFieldNames = {"position", "velocity", "pressure", "vorticity",
                                              "free_surface", "kind", "global_id", "rank"};
// Written only when asked for by name: why a particle has p = 0 (0 interior, 1 arc method, 2 WLS
// fallback, 3 PND ratio, 4 angular gap, 5 surface sheet; Simulation::surface_reason).
const std::vector<std::string> kExtraFields = {"surface_reason"};
// Written only where a part stores them: the eddy viscosity of parts.viscosity's closures, and
// the k-epsilon closure's k [m^2/s^2] and eps [m^2/s^3].
const std::vector<std::string> kPartFields = {"eddy_viscosity", "tke", "dissipation"};
}

class FieldOutput : public Part {
 public:
  FieldOutput(Config& cfg, const std::string& dir) : dir_(dir) {
    interval_ = cfg.require_double("interval", 1e-9, 1e9);
    std::vector<std::string> allowed = kFieldNames;
    allowed.insert(allowed.end(), kPartFields.begin(), kPartFields.end());
    allowed.insert(allowed.end(), kExtraFields.begin(), kExtraFields.end());
    names_defaulted_ = !cfg.has("names");
    names_ = cfg.get_string_list("names", kFieldNames, allowed);
    file_ = cfg.file();
    key_ = cfg.full_key("names");
    bool has_pos = false;
    for (auto& n : names_) has_pos = has_pos || n == "position";
    if (!has_pos) names_.insert(names_.begin(), "position");
  }
  const char* name() const override { return "field_output"; }
  unsigned setup(Simulation& sim) override {
    phase_ = register_phase("output");
    MPI_Comm_rank(sim.comm(), &rank_);
    // The parts' set-up has run (field output is added after them): their fields exist now.
    for (auto& name : kPartFields) {
      h_part_[name] = sim.particles().find_real(name);
      const bool want = std::find(names_.begin(), names_.end(), name) != names_.end();
      if (want && h_part_[name] < 0)
        throw InputError(file_, key_, "'" + name + "' needs " +
                                          (name == "eddy_viscosity" ? "an eddy-viscosity closure (parts.viscosity.mixing_length, smagorinsky or k_epsilon)"
                                                                    : "the k-epsilon closure (parts.viscosity.k_epsilon)"));
      if (names_defaulted_ && h_part_[name] >= 0) names_.push_back(name);
    }
    if (rank_ == 0) std::filesystem::create_directories(dir_ + "/fields");
    MPI_Barrier(sim.comm());
    return kPostStep;  // the initial state is written by the post-step call after set-up
  }
  void save_state(Simulation&, PartState& s) const override {
    s["times"] = times_;
    s["next"] = {next_};
  }
  void restore_state(Simulation& sim, const PartState& s) override {
    if (!s.count("times")) return;
    times_ = s.at("times");
    next_ = s.at("next").at(0);
    n_global_ = sim.n_global();  // collective, before the rank-0-only XDMF writer
    if (rank_ == 0) write_xdmf(sim);
  }
  void post_step(Simulation& sim) override {
    if (sim.time() + 1e-12 >= next_) write(sim);
  }
  void finish(Simulation& sim, Json& out) override {
    // The final state (not after a failure: that state is the broken one; the dump has the last good).
    if (!sim.failed() && (times_.empty() || times_.back() < sim.time() - 1e-12)) write(sim);
    out.set("outputs", (long)times_.size());
    out.set("xdmf", dir_ + "/fields.xdmf");
  }

 private:
  std::string dir_;
  Real interval_ = 0, next_ = 0;
  std::vector<std::string> names_;
  bool names_defaulted_ = false;
  std::string file_, key_;
  std::map<std::string, ParticleStore::Handle> h_part_;
  std::vector<double> times_;
  long n_global_ = 0;
  bool topology_written_ = false;
  int rank_ = 0;
  PhaseId phase_ = 0;

  std::string file_name(size_t k) const {
    char b[64];
    std::snprintf(b, sizeof b, "fields/fields_%05zu.h5", k);
    return b;
  }

  void write(Simulation& sim) {
    ScopedPhase ph(phase_);
    ParticleStore& ps = sim.particles();
    const long n = ps.n_local();
    const size_t k = times_.size();
    H5File f(dir_ + "/" + file_name(k), H5File::Mode::Write, sim.comm());
    f.attr("time", sim.time());
    f.attr("step", (double)sim.step_count());
    auto vec3 = [&](const Real* src) {
      std::vector<double> v((size_t)n * 3, 0.0);
      for (long i = 0; i < n; ++i)
        for (int d = 0; d < kDim; ++d) v[(size_t)i * 3 + d] = src[(size_t)i * kDim + d];
      return v;
    };
    for (auto& name : names_) {
      if (name == "position") f.write("position", vec3(ps.real(ps.pos)).data(), n, 3);
      if (name == "velocity") f.write("velocity", vec3(ps.real(ps.vel)).data(), n, 3);
      if (name == "pressure") f.write("pressure", ps.real(sim.h_pressure), n, 1);
      if (name == "free_surface") f.write("free_surface", ps.integer(sim.h_surface), n);
      if (name == "kind") f.write("kind", ps.integer(ps.kind), n);
      if (name == "surface_reason") {
        // Before the first step (or when the particles have moved ranks since) there is none: 0.
        const std::vector<char>& why = sim.surface_reason();
        std::vector<std::int64_t> r(n, 0);
        if ((long)why.size() == n)
          for (long i = 0; i < n; ++i) r[i] = why[i];
        f.write("surface_reason", r.data(), n);
      }
      if (h_part_.count(name)) f.write(name, ps.real(h_part_[name]), n, 1);
      if (name == "global_id") f.write("global_id", ps.integer(ps.gid), n);
      if (name == "rank") {
        std::vector<std::int64_t> r(n, rank_);
        f.write("rank", r.data(), n);
      }
      if (name == "vorticity") {
        sim.halo().update(ps, {ps.vel}, {}, sim.comm());
        std::vector<Real> w;
        if (sim.neighbors().n_local() == ps.n_local() &&
            sim.stencils().grad.size() == (size_t)sim.neighbors().n_entries() * kDim)
          compute_vorticity(ps, sim.neighbors(), sim.stencils(), w);
        else
          w.assign(n, 0.0);  // before the first step: no stencils yet, the fluid is at rest
        f.write("vorticity", w.data(), n, 1);
      }
    }
    f.close();
    n_global_ = sim.n_global();
    if (!topology_written_) write_topology(sim, n);
    times_.push_back(sim.time());
    next_ = sim.time() + interval_;
    if (rank_ == 0) write_xdmf(sim);
  }

  // Polyvertex connectivity 0 .. N-1, once (the particle count is fixed): ParaView does not need
  // it, but XDMF readers such as meshio's expect a DataItem in every Topology.
  void write_topology(Simulation& sim, long n) {
    long off = 0;
    MPI_Exscan(&n, &off, 1, MPI_LONG, MPI_SUM, sim.comm());
    if (rank_ == 0) off = 0;
    std::vector<std::int64_t> idx(n);
    for (long i = 0; i < n; ++i) idx[i] = off + i;
    H5File f(dir_ + "/fields/topology.h5", H5File::Mode::Write, sim.comm());
    f.write("connectivity", idx.data(), n);
    f.close();
    topology_written_ = true;
  }

  // Rank 0 only: no collective calls in here.
  void write_xdmf(Simulation&) {
    std::ostringstream x;
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (size_t k = 0; k < times_.size(); ++k) {
      const std::string h5 = file_name(k);
      // The particle count is fixed (no inflow or outflow), so every file has n_global_ rows.
      const long N = n_global_;
      x << "   <Grid Name=\"t" << k << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << times_[k] << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << N << "\" NodesPerElement=\"1\">\n"
        << "     <DataItem Dimensions=\"" << N << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
        << "fields/topology.h5:/connectivity</DataItem>\n    </Topology>\n"
        << "    <Geometry GeometryType=\"XYZ\">\n     <DataItem Dimensions=\"" << N
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/position</DataItem>\n    </Geometry>\n";
      for (auto& name : names_) {
        if (name == "position") continue;
        const bool vec = name == "velocity";
        const bool integer = name == "free_surface" || name == "kind" || name == "global_id" || name == "rank" ||
                             name == "surface_reason";
        x << "    <Attribute Name=\"" << name << "\" AttributeType=\"" << (vec ? "Vector" : "Scalar")
          << "\" Center=\"Node\">\n     <DataItem Dimensions=\"" << N << (vec ? " 3" : "") << "\" NumberType=\""
          << (integer ? "Int" : "Float") << "\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/" << name
          << "</DataItem>\n    </Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    write_file_atomically(dir_ + "/fields.xdmf", x.str());
  }
};

std::unique_ptr<Part> make_field_output(Config& cfg, const std::string& output_dir) {
  if (!cfg.has("fields")) {
    cfg.allow("fields");
    return nullptr;
  }
  Config c = cfg.child("fields");
  auto p = std::make_unique<FieldOutput>(c, output_dir);
  c.finish();
  return p;
}

}  // namespace cpm
