#pragma once
// A material = an EOS + a strength model, both selected by data (MaterialParams).
// Interface contract used by the SPH integrator and by `shard point`.
#include <memory>

#include "shard/core/types.hpp"
#include "shard/materials/material_params.hpp"
#include "shard/materials/point_state.hpp"

namespace shard {

class Jh2ElasticPack;

class Material {
 public:
  explicit Material(MaterialParams params);
  ~Material();
  Material(Material&&) noexcept;
  Material& operator=(Material&&) noexcept;
  Material(const Material&);
  Material& operator=(const Material&);

  const MaterialParams& params() const { return params_; }
  const std::string& name() const { return params_.name; }

  /// Model only what a body needs (DEVELOPERS.md): a hydrodynamic body has no deviator,
  /// an elastic body no return mapping, only JH-2 bodies carry damage.
  bool has_deviator() const { return params_.strength != StrengthKind::none; }
  bool has_return_mapping() const {
    return params_.strength == StrengthKind::von_mises || params_.strength == StrengthKind::jh2 ||
           params_.strength == StrengthKind::johnson_cook;
  }
  /// JH-2 bodies, and Johnson–Cook bodies whose material asks for failure, carry damage.
  bool has_damage() const {
    return params_.strength == StrengthKind::jh2 ||
           (params_.strength == StrengthKind::johnson_cook && params_.failure == FailureKind::johnson_cook);
  }
  /// Only Johnson–Cook bodies carry a temperature (adiabatic heating, johnson_cook.hpp).
  bool has_temperature() const { return params_.strength == StrengthKind::johnson_cook; }

  double rho0() const { return params_.rho0; }
  double shear_modulus() const { return has_deviator() ? params_.G : 0.0; }

  /// EOS pressure at (rho, e) including the point's bulking pressure dP where the EOS has one.
  /// Same as pressure(rho, e, dP, 0): for a JH-2 body the tensile floor is −T.
  double pressure(double rho, double e, double dP = 0.0) const;
  /// EOS pressure at damage D: for JH-2 bodies (and the JH-2 polynomial EOS with T > 0) it
  /// is bounded below by −T (1 − D) (method.md §7 step 15).
  double pressure(double rho, double e, double dP, double D) const;
  /// Isentropic bulk modulus K = ρ ∂P/∂ρ at (rho, e), Pa; positive.
  double bulk_modulus(double rho, double e) const;
  /// Elastic longitudinal sound speed c_L = sqrt((K + 4G/3)/ρ) (method.md §1: elastic c_L
  /// even while yielding or damaged); for ρ < ρ0 the solid's at ρ0, sqrt((K(ρ0) + 4G/3)/ρ0)
  /// (docs/method.md, "Sound speed of expanded material").
  double longitudinal_speed(double rho, double e) const;
  /// Shear sound speed c_S = sqrt(G/max(ρ, ρ0)) (0 for hydrodynamic bodies).
  double shear_speed(double rho) const;

  /// Constitutive update over one (stage) step dt (method.md §6 and §7):
  /// from the committed state `old` at tⁿ, the rate of deformation `d` (3D, with spin),
  /// and the new density rho_new and specific energy e_new, compute out.S (trial, return
  /// mapping, Jaumann rotation), out.P (EOS, bulking, tensile floor) and the damage state.
  /// `old` is not modified unless it is `out` itself (an update in place), so a predictor
  /// stage can call this without committing.
  /// `nonlocal_driver`: for a JH-2 material with a damage_length, the averaged damage driver
  /// of the point's neighbourhood (jh2_strength.hpp, "Nonlocal damage"); null or ignored
  /// otherwise. A pointer, not a by-value optional: that is built in memory and read back
  /// wider than written, a store-forwarding stall per particle.
  /// Throws std::runtime_error if the iterative JH-2 update does not converge.
  void update(const PointState& old, const StrainRate& d, double dt, double rho_new,
              double e_new, Jh2Update mode, PointState& out,
              const double* nonlocal_driver = nullptr) const;

  /// The explicit update on SIMD packs for the points whose step is elastic
  /// (jh2_elastic_pack.hpp): JH-2 strength with the JH-2 polynomial EOS and local damage;
  /// null for every other material.
  const Jh2ElasticPack* elastic_pack() const;

  /// The nonlocal damage length ℓ, m (0: local damage, the paper's).
  double damage_length() const {
    return params_.strength == StrengthKind::jh2 ? params_.damage_length : 0.0;
  }

  /// Initial state at rest at density rho and energy e (S = 0, D = 0).
  PointState initial_state(double rho, double e) const;

 private:
  MaterialParams params_;
  struct Models;  // the EOS and strength variants, chosen from params_ at construction
  std::unique_ptr<Models> models_;
};

}  // namespace shard
