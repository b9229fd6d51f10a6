#include "cpm/io/checkpoint.hpp"

#include <stdexcept>

#include "cpm/core/error.hpp"
#include "cpm/io/h5file.hpp"

namespace cpm {

namespace {
const char* kFormat = "cpm-checkpoint-1";
}

void write_checkpoint(Simulation& sim, const std::string& path, const std::string& config_text) {
  ParticleStore& ps = sim.particles();
  H5File f(path, H5File::Mode::Write, sim.comm());
  f.attr("format", std::string(kFormat));
  f.attr("time", sim.time());
  f.attr("step", (double)sim.step_count());
  f.attr("dt", sim.dt());
  f.attr("vmax", (double)sim.last_stats().vmax);
  f.attr("ksp_total", (double)sim.total_ksp_iterations());
  f.attr("config", config_text);
  const long n = ps.n_local();
  for (auto& fld : ps.real_fields()) f.write("particles_" + fld.name, fld.data.data(), n, fld.ncomp);
  for (auto& fld : ps.int_fields()) f.write("particles_" + fld.name, fld.data.data(), n);
  int rank;
  MPI_Comm_rank(sim.comm(), &rank);
  std::vector<std::string> names;
  for (auto& part : sim.parts()) {
    PartState st;
    part->save_state(sim, st);
    for (auto& [key, values] : st) {
      // Replicated state: rank 0 writes it as a one-column dataset.
      std::string name = std::string("part_") + part->name() + "__" + key;
      f.write(name, values.data(), rank == 0 ? (long)values.size() : 0, 1);
    }
  }
  f.close();
}

RestartInfo read_checkpoint(const std::string& path, ParticleStore& ps, MPI_Comm comm) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::unique_ptr<H5File> f;
  try {
    f = std::make_unique<H5File>(path, H5File::Mode::Read, comm);
  } catch (const std::exception&) {
    throw InputError(path + ": cannot open the checkpoint (is it an HDF5 file written by cpm?)");
  }
  std::string fmt;
  try {
    fmt = f->attr_string("format");
  } catch (const std::exception&) {
  }
  if (fmt != kFormat) throw InputError(path + ": not a cpm checkpoint (format '" + fmt + "', expected '" + kFormat + "')");
  RestartInfo r;
  r.time = f->attr_double("time");
  r.step = (long)f->attr_double("step");
  r.dt = f->attr_double("dt");
  r.vmax = f->attr_double("vmax");
  r.ksp_total = (long)f->attr_double("ksp_total");
  const long n_global = f->rows("particles_global_id");
  const long first = n_global * rank / size, n = n_global * (rank + 1) / size - first;
  ps.resize_local((int)n);
  for (auto& fld : ps.real_fields()) {
    std::string name = "particles_" + fld.name;
    if (!f->has(name)) throw InputError(path + ": the checkpoint lacks particle field '" + fld.name + "' that this scene needs (was it written for another input?)");
    auto v = f->read_real(name, first, n, fld.ncomp);
    std::copy(v.begin(), v.end(), ps.real(ps.find_real(fld.name)));
  }
  for (auto& fld : ps.int_fields()) {
    std::string name = "particles_" + fld.name;
    if (!f->has(name)) throw InputError(path + ": the checkpoint lacks particle field '" + fld.name + "'");
    auto v = f->read_int(name, first, n);
    std::copy(v.begin(), v.end(), ps.integer(ps.find_int(fld.name)));
  }
  for (auto& name : f->dataset_names()) {
    if (name.rfind("part_", 0) != 0) continue;
    auto sep = name.find("__");
    std::string part = name.substr(5, sep - 5), key = name.substr(sep + 2);
    r.parts[part][key] = f->read_real(name, 0, f->rows(name), 1);
  }
  return r;
}

}  // namespace cpm
