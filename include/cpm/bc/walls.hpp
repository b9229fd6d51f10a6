#pragma once
#include <memory>
#include <string>
#include <vector>

#include "cpm/neighbor/mirror_planes.hpp"

namespace cpm {

// Motion of a wall along its own normal (a piston wavemaker): displacement, velocity and
// acceleration at time t. Registered by the part that moves the wall.
class WallMotion {
 public:
  virtual ~WallMotion() = default;
  virtual void state(double t, Real& disp, Real& vel, Real& acc) const = 0;
};

// Straight walls modelled by mirror particles (numerics reference, Section 5). Holds the mirror
// planes at the current time and the wall kinematics that set the mirrors' velocity and pressure.
// Not collective; every rank holds the same walls.
class Walls {
 public:
  struct Spec {
    std::string name;
    Vec point{};   // a point on the wall at its home position
    Vec normal{};  // unit normal into the fluid
    bool no_slip = false;
  };

  int add(const Spec& s);
  void set_motion(int wall, std::shared_ptr<const WallMotion> m);
  // Moves the planes to time t (no-op for static walls).
  void set_time(double t);
  // Records the wall velocities at the start of a step (t^k): the mirror v* is reflected about
  // them (see image_vstar).
  void begin_step() { vel_start_ = vel_; }
  int size() const { return (int)specs_.size(); }
  const Spec& spec(int w) const { return specs_[w]; }
  const MirrorPlanes& planes() const { return planes_; }
  bool moving(int w) const { return motion_[w] != nullptr; }
  Real velocity(int w) const { return vel_[w]; }  // along the normal
  Real acceleration(int w) const { return acc_[w]; }
  Real displacement(int w) const { return disp_[w]; }

  // Velocity of the image of a source particle (position x, velocity u) under mask: for each
  // reflection, no-slip u' = 2 u_w - u, free-slip u' = u - 2 ((u - u_w).n) n.
  void image_velocity(ImageMask mask, const Real* u, Real* out) const;
  // A neighbour's velocity as seen from the particle: u itself for a real neighbour (mask 0),
  // its image (written into scratch) for a mirror one.
  const Real* neighbor_velocity(ImageMask mask, const Real* u, Real* scratch) const {
    if (!mask) return u;
    image_velocity(mask, u, scratch);
    return scratch;
  }
  // Velocity reflected across the planes of mask as a free-slip wall would, then plus dt*g:
  // the mirror value for v* (numerics reference, Section 11: reflecting v* itself puts a false
  // divergence into the bed row). v^k is reflected about the wall velocity at t^k, the time level
  // of v^k: fluid moving rigidly with an accelerating paddle then has div v* = 0, and the
  // paddle's acceleration enters once, through the Neumann condition dp/dn = rho (g - a_w).n.
  void image_vstar(ImageMask mask, const Real* u_old, const Vec& g, Real dt, Real* out) const;
  // Pressure offset of the image: p_image = p_source + offset, from dp/dn = rho (g - a_w).n
  // applied across each plane in turn (p_k' = p_k - 2 d rho (g - a_w).n).
  Real image_pressure_offset(ImageMask mask, const Real* x, Real rho, const Vec& g) const;

  // Keeps particles at least min_dist inside every wall; a particle found beyond the wall (d < 0)
  // is counted as crossed. Normal velocity into the wall is set to the wall's. Returns the number
  // of crossings; pushes counts how many were moved. With energy (one entry per wall), the
  // energy each wall's push-back gives the pushed particles (mass m each, gravity g: kinetic
  // plus potential, J per unit width in 2D) is added to energy[w]; a moving paddle does work on
  // the water this way as well as through the pressure.
  int enforce(int n, Real* x, Real* v, Real min_dist, long& pushes, double* energy = nullptr, Real m = 0,
              const Vec* g = nullptr) const;

 private:
  std::vector<Spec> specs_;
  std::vector<std::shared_ptr<const WallMotion>> motion_;
  std::vector<Real> disp_, vel_, acc_, vel_start_;
  MirrorPlanes planes_;
};

}  // namespace cpm
