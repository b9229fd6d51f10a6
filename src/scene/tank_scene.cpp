#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "cpm/core/error.hpp"
#include "cpm/core/log.hpp"
#include "cpm/scene/initial_waves.hpp"
#include "cpm/scene/parts.hpp"

namespace cpm {
namespace {

// A water block; its top may carry an initial wave (fluid[].initial).
struct Block {
  Vec lo, hi;
  enum class Init { Still, Standing, Solitary, BoxVortex } init = Init::Still;
  Real vortex_speed = 0;
  CosineSurface cosine;
  std::shared_ptr<GrimshawSolitary> solitary;
  Real crest_x = 0;
  Real eta(Real x) const {
    if (init == Init::Standing) return 0;  // starts flat, moving
    if (init == Init::Solitary) return solitary->eta(x - crest_x);
    return 0;
  }
};

// fluid[].initial: {type: still | standing_wave | solitary | box_vortex, ...}.
void read_initial(Config& fc, Block& b, Real g, Real L0) {
  if (!fc.has("initial")) return;
  Config ic = fc.child("initial");
  const std::string type = ic.get_string("type", "still", {"still", "standing_wave", "solitary", "box_vortex"});
  const Real depth = b.hi[1] - b.lo[1];
  if (type == "standing_wave") {
    // A flat lattice with the velocity of the linear standing wave at its zero crossing:
    // eta = a cos(k (x - x0)) sin(w t), u = grad phi, phi = (a w / k) cos(k (x - x0)) cosh(k y) / sinh(k h),
    // so the lattice keeps its exact mass and density (a shaped surface cannot: each column
    // would hold a whole number of particles).
    b.init = Block::Init::Standing;
    b.cosine.amplitude = ic.require_double("amplitude", -depth / 2, depth / 2);
    b.cosine.wavelength = ic.require_double("wavelength", 2 * L0, 1e6);
    b.cosine.x0 = ic.get_double("x0", b.lo[0], -1e6, 1e6);
    b.cosine.depth = depth;
    b.cosine.gravity = g;
  } else if (type == "solitary") {
    b.init = Block::Init::Solitary;
    const Real H = ic.require_double("height", 1e-6, 0.8 * depth);
    b.crest_x = ic.require_double("crest_x", -1e6, 1e6);
    b.solitary = std::make_shared<GrimshawSolitary>(depth, H, g);
  } else if (type == "box_vortex") {
    // The slowest Stokes eigenmode of a closed W x H box with free-slip walls, psi = (U / k)
    // sin(pi x' / W) sin(pi y' / H): vorticity proportional to psi, so it is also an exact
    // Navier-Stokes solution, decaying as exp(-nu pi^2 (1/W^2 + 1/H^2) t) (viscous tests).
    b.init = Block::Init::BoxVortex;
    b.vortex_speed = ic.require_double("speed", -100.0, 100.0);
  }
  ic.finish();
}

// Deterministic perturbation in [-1, 1] from (global id, component, seed): the same particle gets
// the same offset at any rank count.
Real hashed_uniform(std::uint64_t id, int comp, std::uint64_t seed) {
  std::uint64_t z = id * 0x9E3779B97F4A7C15ull + (std::uint64_t)comp * 0xBF58476D1CE4E5B9ull + seed;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * ((z >> 11) * (1.0 / 9007199254740992.0)) - 1.0;
}

StepParams read_params(Config& cfg, Real L0) {
  StepParams p;
  p.L0 = L0;
  Config ph = cfg.child("physics");
  p.rho = ph.get_double("density", 1000.0, 1e-3, 1e6);
  p.gravity = ph.get_vec("gravity", kDim == 2 ? Vec{0.0, -9.81} : Vec{});
  ph.finish();

  Config tc = cfg.child("time");
  p.t_end = tc.require_double("end", 1e-9, 1e9);
  p.max_steps = tc.get_int("max_steps", -1, -1);
  p.retries = (int)tc.get_int("retries", 0, 0, 20);
  if (p.max_steps == 0) tc.fail("max_steps", "must be a positive number of steps, or -1 for no limit");
  const bool has_dt = tc.has("dt"), has_c = tc.has("courant");
  if (has_dt && has_c) tc.fail("dt", "give either time.dt (fixed step) or time.courant (adaptive), not both");
  if (has_dt && tc.has("dt_max"))
    tc.fail("dt_max", "applies only to the adaptive step (time.courant); with a fixed time.dt leave it out");
  if (has_dt) {
    p.fixed_dt = true;
    p.dt = tc.require_double("dt", 1e-12, 10.0);
  } else {
    p.fixed_dt = false;
    p.courant = tc.get_double("courant", 0.25, 1e-6, 2.0);
    p.dt_max = tc.require_double("dt_max", 1e-12, 10.0);
  }
  tc.finish();

  Config nc = cfg.child("cpm");
  p.re = nc.get_double("influence_radius", 2.1, 1.5, 4.0) * p.L0;
  p.skin = nc.get_double("skin", 0.3, 0.05, 2.0) * p.L0;
  p.arc_radius = nc.get_double("arc_radius", 1.0, 0.5, 2.0) * p.L0;
  p.arc_min_gap = nc.get_double("arc_min_gap", 0.0, 0.0, 45.0) * M_PI / 180.0;
  p.arc_wall_skin = nc.get_double("arc_wall_skin", 0.5, 0.0, 1.0) * p.L0;
  p.surface_pnd_ratio = nc.get_double("surface_pnd_ratio", 0.0, 0.0, 1.0);
  p.surface_max_gap = nc.get_double("surface_max_gap", 90.0, 0.0, 180.0) * M_PI / 180.0;
  p.surface_neighbor_fraction = nc.get_double("surface_neighbor_fraction", 0.0, 0.0, 1.0);
  p.ppe_diagonal_shift = nc.get_double("ppe_diagonal_shift", 0.0, 0.0, 0.1);
  p.ppe_gather = nc.get_bool("ppe_gather", false);
  p.wls.re = p.re;
  p.wls.scale = p.L0;
  p.wls.weight = parse_weight(nc.get_string("weight", "quadratic", {"one", "quadratic", "lsmps", "mps"}));
  p.wls.max_condition = nc.get_double("max_condition", 1e10, 10.0, 1e16);
  std::string src = nc.get_string("source", "mixed", {"mixed", "divergence", "pnd"});
  p.source = src == "mixed" ? StepParams::Source::Mixed
                            : src == "pnd" ? StepParams::Source::Pnd : StepParams::Source::Divergence;
  p.gamma = nc.get_double("gamma", 0.05, 0.0, 1.0);
  p.density_relaxation_time = nc.get_double("density_relaxation_time", 0.0, 0.0, 1e3);
  if (nc.has("density_relaxation_time") && nc.has("gamma"))
    nc.fail("density_relaxation_time", "give either gamma (a fraction per step) or density_relaxation_time "
                                        "(a time in s), not both");
  p.density_measure = nc.get_string("density_measure", "voronoi", {"voronoi", "pnd"}) == "voronoi"
                          ? StepParams::DensityMeasure::Voronoi : StepParams::DensityMeasure::Pnd;
  // The Voronoi cell of a particle beside the surface is bounded by the surface particles, so it
  // is a fair density there; its PND is not (truncated kernel).
  p.pnd_source_near_surface =
      nc.get_bool("pnd_source_near_surface", p.density_measure == StepParams::DensityMeasure::Voronoi);
  p.pnd_term = nc.get_string("pnd_term", "position", {"position", "pressure"}) == "position"
                   ? StepParams::PndTerm::Position : StepParams::PndTerm::Pressure;
  p.clamp_negative_pressure = nc.get_bool("clamp_negative_pressure", true);
  {
    const std::string ev = nc.get_string("enclosed_voids", "surface", {"surface", "report", "interior"});
    p.find_enclosed_voids = ev != "surface";
    p.enclosed_voids_interior = ev == "interior";
    if (nc.has("enclosed_void_max_area") && !p.enclosed_voids_interior)
      nc.fail("enclosed_void_max_area", "is used only with enclosed_voids: interior");
    p.enclosed_void_max_area = nc.get_double("enclosed_void_max_area", 1.0, 0.01, 100.0);
  }
  p.first_order_surface_gradient =
      nc.get_string("surface_gradient", "first", {"first", "second"}) == "first";
  p.wall_min_distance = nc.get_double("wall_min_distance", 0.25, 0.0, 0.5) * p.L0;
  p.max_speed = nc.get_double("max_speed", 0.0, 0.0);
  p.inject_nan_step = nc.get_int("inject_nan_at_step", -1, -1);
  nc.finish();
  if (p.arc_radius * 2 >= p.re)
    nc.fail("arc_radius", "2 x arc_radius must be below influence_radius (both in units of the spacing)");

  Config par = cfg.child("parallel");
  p.repartition_imbalance = par.get_double("repartition_imbalance", 1.25, 1.0, 100.0);
  par.finish();
  return p;
}

}  // namespace

std::unique_ptr<Simulation> build_scene(Config& cfg, MPI_Comm comm, const std::string& output_override,
                                        RunSettings& run, long max_steps_override, const SceneHooks& hooks) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  run.input_file = cfg.file();
  cfg.expect_keys({"scene", "domain", "particles", "fluid", "walls", "physics", "time", "cpm", "parallel",
                   "ppe", "parts", "output", "fields", "checkpoint"});
  cfg.get_string("scene", "tank");
  Config pc = cfg.child("particles");
  const Real L0 = pc.require_double("spacing", 1e-6, 10.0);
  Real perturb = pc.get_double("perturbation", 0.0, 0.0, 0.45);
  long seed = pc.get_int("seed", 1, 0);
  // particles.extra: single fluid particles at given points, [x1, y1, x2, y2, ...] (splash
  // droplets, seeding), at rest, after the blocks.
  std::vector<double> extra = pc.get_double_list("extra", {});
  if (extra.size() % kDim != 0) pc.fail("extra", "must list x, y pairs: [x1, y1, x2, y2, ...]");
  pc.finish();
  StepParams p = read_params(cfg, L0);
  if (max_steps_override > 0) {
    p.max_steps = max_steps_override;
    cfg.used()["time"]["max_steps"] = max_steps_override;
  }

  Config dc = cfg.child("domain");
  Vec dlo = dc.require_vec("lo"), dhi = dc.require_vec("hi");
  for (int d = 0; d < kDim; ++d)
    if (dhi[d] - dlo[d] < 2 * (p.re + p.skin))
      dc.fail("hi", "the domain must be larger than lo by at least two cell widths (2 (r_e + skin)) in every direction");
  dc.finish();

  std::vector<Block> blocks;
  auto fluid = cfg.child_list("fluid");
  if (fluid.empty()) cfg.fail("fluid", "is required: a list of water blocks, each {lo: [x, y], hi: [x, y]}");
  for (auto& fc : fluid) {
    Block b;
    b.lo = fc.require_vec("lo");
    b.hi = fc.require_vec("hi");
    // The block's own extent first: the initial wave's ranges are taken from its depth.
    for (int d = 0; d < kDim; ++d) {
      if (b.hi[d] <= b.lo[d]) fc.fail("hi", "must be above lo in every component");
      if (b.lo[d] < dlo[d] || b.hi[d] > dhi[d]) fc.fail("lo", "the fluid block lies (partly) outside the domain box");
      Real cells = (b.hi[d] - b.lo[d]) / L0;
      if (cells < 3) fc.fail("hi", "the spacing is too coarse for this block: fewer than 3 particles across");
    }
    read_initial(fc, b, norm(p.gravity), L0);
    const Real crest = b.init == Block::Init::Standing ? 1.5 * std::fabs(b.cosine.amplitude)
                       : b.init == Block::Init::Solitary ? b.solitary->eta(0) : 0;
    if (b.hi[1] + crest > dhi[1]) fc.fail("initial", "the initial wave reaches above the domain box");
    fc.finish();
    for (auto& o : blocks) {
      bool overlap = true;
      for (int d = 0; d < kDim; ++d) overlap = overlap && b.lo[d] < o.hi[d] && o.lo[d] < b.hi[d];
      if (overlap) fc.fail("lo", "fluid blocks overlap");
    }
    blocks.push_back(b);
  }

  auto sim = std::make_unique<Simulation>(comm, p);
  auto wall_cfgs = cfg.child_list("walls");
  for (auto& wc : wall_cfgs) {
    Walls::Spec s;
    s.name = wc.require_string("name");
    s.point = wc.require_vec("point");
    s.normal = wc.require_vec("normal");
    if (norm(s.normal) < 1e-12) wc.fail("normal", "must be a non-zero vector pointing into the fluid");
    s.no_slip = wc.get_string("slip", "free", {"free", "no_slip"}) == "no_slip";
    wc.finish();
    if (sim->walls().size() >= kMaxPlanes) wc.fail("name", "at most 8 walls");
    sim->walls().add(s);
    const auto& pl = sim->walls().planes().plane(sim->walls().size() - 1);
    for (auto& b : blocks)
      for (int corner = 0; corner < (1 << kDim); ++corner) {
        Real x[kDim];
        for (int d = 0; d < kDim; ++d) x[d] = (corner >> d) & 1 ? b.hi[d] : b.lo[d];
        Real dist = 0;
        for (int d = 0; d < kDim; ++d) dist += (x[d] - pl.point[d]) * pl.normal[d];
        if (dist < -1e-9) wc.fail("point", "a fluid block lies behind wall '" + s.name + "' (normal points into the fluid)");
      }
  }

  Config oc = cfg.child("output");
  std::string stem = std::filesystem::path(cfg.file()).stem().string();
  run.output_dir = oc.get_string("dir", "output/" + stem);
  if (!output_override.empty()) {
    run.output_dir = output_override;
    cfg.used()["output"]["dir"] = output_override;
  }
  run.log_interval = oc.get_int("log_interval", 50, 0);
  run.diagnostics_interval = oc.get_int("diagnostics_interval", 10, 1);
  oc.finish();

  sim->set_ppe_options(cfg.free_map("ppe"));

  // Parts the scene lists, in the order of the registry, each built only when named.
  PartContext ctx{sim->params(), run, std::filesystem::path(cfg.file()).parent_path().string(), comm};
  Config parts = cfg.child("parts");
  for (auto& entry : builtin_parts()) {
    parts.allow(entry.name);
    if (!parts.has(entry.name)) continue;
    Config pcfg = parts.child(entry.name);
    sim->add_part(entry.make(pcfg, ctx));
    pcfg.finish();
  }
  parts.finish();
  Config none(YAML::Node(YAML::NodeType::Map), cfg.file(), "output");
  sim->add_part(make_diagnostics(none, ctx));
  // Output and checkpoint parts come last: a stop checkpoint then sees every row of its step.
  if (hooks.add_parts) hooks.add_parts(*sim, cfg, run);
  cfg.finish();

  {
    // Rank 0 makes the folder and checks that it can write there; every rank learns the outcome
    // (a filesystem error on rank 0 alone would otherwise abort the run as an internal error).
    std::string why;
    if (rank == 0) {
      std::error_code ec;
      std::filesystem::create_directories(run.output_dir, ec);
      if (ec) {
        why = ec.message();
      } else {
        const std::string probe = run.output_dir + "/.cpm_write_test";
        std::FILE* f = std::fopen(probe.c_str(), "w");
        if (!f) why = std::strerror(errno);
        else { std::fclose(f); std::remove(probe.c_str()); }
      }
    }
    long len = (long)why.size();
    MPI_Bcast(&len, 1, MPI_LONG, 0, comm);
    if (len > 0) {
      why.resize(len);
      MPI_Bcast(why.data(), (int)len, MPI_CHAR, 0, comm);
      throw InputError(cfg.file(), "output.dir",
                       "cannot write the output folder '" + run.output_dir + "' (" + why +
                           "); choose another (--output DIR or output.dir)");
    }
  }
  // Particles: each rank generates every lattice point and keeps those with id % size == rank;
  // the first partition then sends them to the owners of their cells. A restart reads them.
  ParticleStore& ps = sim->particles();
  if (hooks.load_particles) {
    hooks.load_particles(*sim);
  } else {
  std::vector<Real> xs;
  std::vector<std::int64_t> ids;
  std::int64_t gid = 0;
  std::vector<Real> vs;  // initial velocities of the kept particles
  for (auto& b : blocks) {
    int nx = (int)std::lround((b.hi[0] - b.lo[0]) / L0);
    const int ny0 = (int)std::lround((b.hi[1] - b.lo[1]) / L0);
    // A block with an initial wave is built column by column (wave_columns): round(height / L0)
    // particles evenly spread over the local water height, each column as wide as makes every
    // particle's cell L0^2, so the columns hold the wave's water and sit at the rest density;
    // other blocks are the plain lattice. Every rank walks the same loops, so the ids do not
    // depend on the rank count.
    const bool still = b.init != Block::Init::Solitary;
    std::vector<int> ny(nx, ny0);
    std::vector<Real> dy(nx, L0), cx(nx);
    for (int i = 0; i < nx; ++i) cx[i] = b.lo[0] + (i + 0.5) * L0;
    if (!still) {
      WaveColumns wc = wave_columns(b.lo[0], b.hi[0], b.hi[1] - b.lo[1], L0, [&](Real x) { return b.eta(x); });
      nx = (int)wc.x.size();
      ny = wc.ny;
      dy = wc.dy;
      cx = wc.x;
    }
    // Lattice blocks number row by row, a solitary-wave block column by column.
    const int n_outer = still ? ny0 : nx;
    for (int o = 0; o < n_outer; ++o)
      for (int in = 0, n_in = still ? nx : ny[o]; in < n_in; ++in, ++gid) {
        const int i = still ? in : o, j = still ? o : in;
        if (gid % size != rank) continue;
        Real x = cx[i], y = b.lo[1] + (j + 0.5) * dy[i];
        Real pt[2] = {x, y};
        bool excluded = false;
        for (auto& part : sim->parts()) excluded = excluded || part->excludes_fluid(pt);
        if (excluded) continue;
        Real u = 0, v = 0;
        if (b.init == Block::Init::Solitary) {
          u = b.solitary->u(x - b.crest_x, y - b.lo[1]);
          v = b.solitary->v(x - b.crest_x, y - b.lo[1]);
        } else if (b.init == Block::Init::Standing) {
          b.cosine.velocity(x, y - b.lo[1], u, v);
        } else if (b.init == Block::Init::BoxVortex) {
          // u = d psi / dy, v = -d psi / dx with psi = (U / kx) sin(kx x') sin(ky y'): |u| <= U.
          const Real W = b.hi[0] - b.lo[0], H = b.hi[1] - b.lo[1], kx = M_PI / W, ky = M_PI / H;
          const Real xp = x - b.lo[0], yp = y - b.lo[1];
          u = b.vortex_speed * (ky / kx) * std::sin(kx * xp) * std::cos(ky * yp);
          v = -b.vortex_speed * std::cos(kx * xp) * std::sin(ky * yp);
        }
        if (perturb > 0) {
          x += perturb * L0 * hashed_uniform(gid, 0, seed);
          y += perturb * L0 * hashed_uniform(gid, 1, seed);
        }
        xs.push_back(x);
        xs.push_back(y);
        vs.push_back(u);
        vs.push_back(v);
        ids.push_back(gid);
      }
  }
  for (size_t e = 0; e < extra.size() / kDim; ++e, ++gid) {
    for (int d = 0; d < kDim; ++d)
      if (extra[e * kDim + d] <= dlo[d] || extra[e * kDim + d] >= dhi[d])
        pc.fail("extra", "particle " + std::to_string(e) + " lies outside the domain box");
    if (gid % size != rank) continue;
    for (int d = 0; d < kDim; ++d) {
      xs.push_back(extra[e * kDim + d]);
      vs.push_back(0.0);
    }
    ids.push_back(gid);
  }
  const size_t n_fluid_here = ids.size();
  std::vector<Real> fixed;
  for (auto& part : sim->parts()) part->fixed_particles(sim->params(), fixed);
  for (size_t f = 0; f < fixed.size() / kDim; ++f, ++gid) {
    if (gid % size != rank) continue;
    for (int d = 0; d < kDim; ++d) xs.push_back(fixed[f * kDim + d]);
    ids.push_back(gid);
  }
  ps.resize_local((int)ids.size());
  for (size_t i = 0; i < ids.size(); ++i) {
    for (int d = 0; d < kDim; ++d) ps.real(ps.pos)[i * kDim + d] = xs[i * kDim + d];
    ps.integer(ps.gid)[i] = ids[i];
    ps.integer(ps.kind)[i] = (int)(i < n_fluid_here ? Kind::Fluid : Kind::Fixed);
    for (int d = 0; d < kDim; ++d) ps.real(ps.vel)[i * kDim + d] = i < n_fluid_here ? vs[i * kDim + d] : 0.0;
  }
  }
  sim->set_output_dir(run.output_dir);
  Real margin = p.re + p.skin;
  sim->initialize(CellGrid(dlo, dhi, margin));
  log_info("cpm: %s: %ld particles, L0 = %g m, r_e = %g m, %d rank(s), parts: %s", cfg.file().c_str(),
           sim->n_global(), L0, p.re, size, [&] {
             std::string s;
             for (auto& n : sim->part_names()) s += (s.empty() ? "" : ", ") + n;
             return s.empty() ? std::string("none") : s;
           }().c_str());
  return sim;
}

}  // namespace cpm
