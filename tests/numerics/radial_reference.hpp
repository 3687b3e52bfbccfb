#pragma once
// An independent answer for the axis: a one-dimensional Lagrangian finite-difference solver
// for radially symmetric motion of a long solid cylinder in plane strain along its axis
// (ε_xx = 0), elastic or elastic–perfectly plastic (von Mises). A test reference only: it
// shares no code with Shard, only the constitutive laws it is meant to check (the linear EOS
// P = K (ρ/ρ0 − 1) and the hypoelastic deviator with radial return, docs/method.md).
//
// Scheme (the classical staggered-grid Lagrangian method, von Neumann & Richtmyer 1950, in
// cylindrical form): nodes at radii r_0 = 0 (the axis, at rest) … r_N (the free surface),
// velocities on the nodes at half steps (leapfrog), density, stress and energy in the cells.
// Per radian and unit length, cell c holds the mass m_c = ρ_c (r_{c+1}² − r_c²)/2. Its strain
// rates are D_rr = (v_{c+1} − v_c)/(r_{c+1} − r_c) and D_θθ = (v_{c+1} + v_c)/(r_{c+1} + r_c),
// whose sum is exactly the rate of the cell's volume. The nodal forces are the derivatives
// of the cells' stress power σ_rr D_rr V + σ_θθ D_θθ V with respect to the node velocities,
// so a uniform stress is an exact equilibrium (also at the axis) and the discrete work of
// the forces is the work the cells take. Time stepping: kick–drift–kick (velocity Verlet),
// the strain rates from the half-step velocities on the half-step geometry. Dissipation: a small linear viscous stress on σ_rr,
// q = c1 ρ c_L Δr D_rr (plus a quadratic one in compression), which vanishes as Δr → 0.
#include <functional>
#include <vector>

namespace shard::testing {

struct RadialMaterial {
  double rho0 = 2500, K = 40e9, G = 30e9;
  double yield = 0;  // von Mises yield stress; 0 = elastic
};

struct RadialOptions {
  double radius = 0.01;  // m, the initial (given-state) radius
  int cells = 400;
  double cfl = 0.5;  // Δt ≤ cfl · Δr0 / c_L (the initial spacing: the strains are small)
  double viscosity_linear = 0.1;     // c1 of q = c1 ρ c_L Δr D_rr (0 = none)
  double viscosity_quadratic = 1.0;  // c2 of −c2 ρ (Δr D_rr)², added in compression only
};

/// Radial-cylinder state and stepping. The initial state is given as functions of the
/// initial radius: the pressure P(r) (hydrostatic, no deviator; the density is
/// ρ0 (1 + P/K)) and the radial velocity v(r).
class RadialReference {
 public:
  RadialReference(const RadialMaterial& m, const RadialOptions& o,
                  const std::function<double(double)>& pressure,
                  const std::function<double(double)>& velocity);

  /// Advance to time t (the last step shortened to land on it).
  void advance_to(double t);
  double time() const { return t_; }

  /// Fields at the Lagrangian (initial) radius r0, linear between cell centres (stress) or
  /// nodes (velocity); σ tension positive.
  double sigma_rr(double r0) const;
  double sigma_tt(double r0) const;
  double sigma_xx(double r0) const;
  double velocity(double r0) const;

  /// Per radian and unit length: the kinetic energy and the stress work done on the cells
  /// since t = 0 (so kinetic + work is conserved, to O(Δt²) by the time stepping).
  double kinetic() const;
  double work() const;
  double max_plastic_strain() const;

  int cells() const { return static_cast<int>(m_.size()); }

 private:
  double cell_value(double r0, const std::vector<double>& f) const;
  void forces();
  void step(double dt);

  RadialMaterial mat_;
  RadialOptions opt_;
  double cL_ = 0;
  double t_ = 0;
  // nodes (N + 1): position, velocity and acceleration at the current time
  std::vector<double> r_, r_init_, v_, a_, node_mass_;
  // cells (N)
  std::vector<double> m_, rc_init_, rho_, P_, Srr_, Stt_, Sxx_, q_, e_, eps_p_;
};

}  // namespace shard::testing
