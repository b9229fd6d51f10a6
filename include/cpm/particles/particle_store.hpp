#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "cpm/core/types.hpp"

namespace cpm {

// Structure-of-arrays particle storage. Owned particles occupy [0, n_local), ghosts (halo copies
// from other ranks) [n_local, n_local + n_ghost). Fields are registered by name during set-up by
// the parts that need them, so a scene stores only the fields its parts use. Each field says
// whether it travels in the halo; all fields travel on migration.
class ParticleStore {
 public:
  struct RealField {
    std::string name;
    int ncomp;
    bool halo;
    std::vector<Real> data;
  };
  struct IntField {
    std::string name;
    bool halo;
    std::vector<std::int64_t> data;
  };
  using Handle = int;

  ParticleStore();

  // Register a field (or return the existing one; halo flags are OR-ed). Not collective, but every
  // rank must register the same fields in the same order.
  Handle add_real(const std::string& name, int ncomp, bool halo);
  Handle add_int(const std::string& name, bool halo);
  Handle find_real(const std::string& name) const;  // -1 if absent
  Handle find_int(const std::string& name) const;
  void set_halo_real(Handle h, bool halo) { reals_[h].halo = reals_[h].halo || halo; }

  Real* real(Handle h) { return reals_[h].data.data(); }
  const Real* real(Handle h) const { return reals_[h].data.data(); }
  std::int64_t* integer(Handle h) { return ints_[h].data.data(); }
  const std::int64_t* integer(Handle h) const { return ints_[h].data.data(); }
  int ncomp(Handle h) const { return reals_[h].ncomp; }

  const std::vector<RealField>& real_fields() const { return reals_; }
  const std::vector<IntField>& int_fields() const { return ints_; }
  std::vector<std::string> field_names() const;
  std::vector<std::string> halo_field_names() const;

  int n_local() const { return n_local_; }
  int n_ghost() const { return n_ghost_; }
  int n_total() const { return n_local_ + n_ghost_; }

  // Resize owned part (drops ghosts). New entries are zero.
  void resize_local(int n);
  // Resize ghost part, keeping owned particles.
  void resize_ghost(int n);
  // Keep owned particles where keep[i] is true, in order (drops ghosts).
  void compact_local(const std::vector<char>& keep);
  // Reorder owned particles: new i = old order[i] (drops ghosts).
  void permute_local(const std::vector<int>& order);

  // Values per particle when all fields are packed (migration) or only halo fields.
  int packed_size(bool halo_only) const;
  void pack(int i, bool halo_only, double* out) const;
  void unpack(int i, bool halo_only, const double* in);

  // Always present: position, velocity, global id, kind.
  Handle pos, vel, gid, kind;

 private:
  std::vector<RealField> reals_;
  std::vector<IntField> ints_;
  int n_local_ = 0, n_ghost_ = 0;
  void resize_all(int n);
};

}  // namespace cpm
