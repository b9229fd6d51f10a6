#include "cpm/particles/particle_store.hpp"

#include <cstring>

namespace cpm {

ParticleStore::ParticleStore() {
  pos = add_real("position", kDim, true);
  vel = add_real("velocity", kDim, false);
  gid = add_int("global_id", true);
  kind = add_int("kind", true);
}

ParticleStore::Handle ParticleStore::add_real(const std::string& name, int ncomp, bool halo) {
  Handle h = find_real(name);
  if (h >= 0) {
    reals_[h].halo = reals_[h].halo || halo;
    return h;
  }
  reals_.push_back({name, ncomp, halo, std::vector<Real>((size_t)n_total() * ncomp, 0.0)});
  return (Handle)reals_.size() - 1;
}

ParticleStore::Handle ParticleStore::add_int(const std::string& name, bool halo) {
  Handle h = find_int(name);
  if (h >= 0) {
    ints_[h].halo = ints_[h].halo || halo;
    return h;
  }
  ints_.push_back({name, halo, std::vector<std::int64_t>((size_t)n_total(), 0)});
  return (Handle)ints_.size() - 1;
}

ParticleStore::Handle ParticleStore::find_real(const std::string& name) const {
  for (size_t i = 0; i < reals_.size(); ++i)
    if (reals_[i].name == name) return (Handle)i;
  return -1;
}
ParticleStore::Handle ParticleStore::find_int(const std::string& name) const {
  for (size_t i = 0; i < ints_.size(); ++i)
    if (ints_[i].name == name) return (Handle)i;
  return -1;
}

std::vector<std::string> ParticleStore::field_names() const {
  std::vector<std::string> n;
  for (auto& f : reals_) n.push_back(f.name);
  for (auto& f : ints_) n.push_back(f.name);
  return n;
}
std::vector<std::string> ParticleStore::halo_field_names() const {
  std::vector<std::string> n;
  for (auto& f : reals_)
    if (f.halo) n.push_back(f.name);
  for (auto& f : ints_)
    if (f.halo) n.push_back(f.name);
  return n;
}

void ParticleStore::resize_all(int n) {
  for (auto& f : reals_) f.data.resize((size_t)n * f.ncomp, 0.0);
  for (auto& f : ints_) f.data.resize((size_t)n, 0);
}

void ParticleStore::resize_local(int n) {
  n_local_ = n;
  n_ghost_ = 0;
  resize_all(n);
}

void ParticleStore::resize_ghost(int n) {
  n_ghost_ = n;
  resize_all(n_local_ + n_ghost_);
}

void ParticleStore::compact_local(const std::vector<char>& keep) {
  int w = 0;
  for (int i = 0; i < n_local_; ++i) {
    if (!keep[i]) continue;
    if (w != i) {
      for (auto& f : reals_)
        for (int c = 0; c < f.ncomp; ++c) f.data[(size_t)w * f.ncomp + c] = f.data[(size_t)i * f.ncomp + c];
      for (auto& f : ints_) f.data[w] = f.data[i];
    }
    ++w;
  }
  resize_local(w);
}

void ParticleStore::permute_local(const std::vector<int>& order) {
  resize_ghost(0);
  for (auto& f : reals_) {
    std::vector<Real> d(f.data.size());
    for (size_t i = 0; i < order.size(); ++i)
      for (int c = 0; c < f.ncomp; ++c) d[i * f.ncomp + c] = f.data[(size_t)order[i] * f.ncomp + c];
    f.data.swap(d);
  }
  for (auto& f : ints_) {
    std::vector<std::int64_t> d(f.data.size());
    for (size_t i = 0; i < order.size(); ++i) d[i] = f.data[order[i]];
    f.data.swap(d);
  }
}

int ParticleStore::packed_size(bool halo_only) const {
  int n = 0;
  for (auto& f : reals_)
    if (!halo_only || f.halo) n += f.ncomp;
  for (auto& f : ints_)
    if (!halo_only || f.halo) n += 1;
  return n;
}

// Integers travel as doubles: exact for |v| < 2^53, which global ids and kinds respect.
void ParticleStore::pack(int i, bool halo_only, double* out) const {
  for (auto& f : reals_) {
    if (halo_only && !f.halo) continue;
    std::memcpy(out, &f.data[(size_t)i * f.ncomp], sizeof(double) * f.ncomp);
    out += f.ncomp;
  }
  for (auto& f : ints_) {
    if (halo_only && !f.halo) continue;
    *out++ = (double)f.data[i];
  }
}

void ParticleStore::unpack(int i, bool halo_only, const double* in) {
  for (auto& f : reals_) {
    if (halo_only && !f.halo) continue;
    std::memcpy(&f.data[(size_t)i * f.ncomp], in, sizeof(double) * f.ncomp);
    in += f.ncomp;
  }
  for (auto& f : ints_) {
    if (halo_only && !f.halo) continue;
    f.data[i] = (std::int64_t)*in++;
  }
}

}  // namespace cpm
