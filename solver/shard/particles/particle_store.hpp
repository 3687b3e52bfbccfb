#pragma once
// Structure-of-arrays particle store (method.md §2). Owned particles occupy [0, n_owned);
// halo copies of particles owned elsewhere (another rank) occupy [n_owned, size()): they
// carry the registry's halo fields, are read by the pair passes like owned particles and are
// never integrated here. Wall and axis images are not stored: they are rows of the pair
// inputs (boundaries/images.hpp). The fields are declared once, with their units and
// carriers, in field_registry.hpp; the functions here iterate that list.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shard {

/// Which bodies carry a field (method.md §6: model only what a body needs). A store
/// allocates a field when any of its bodies carries it.
enum class Carrier : std::uint8_t {
  every,     // every particle
  strength,  // bodies with a deviator (any strength model but "none")
  plastic,   // bodies whose strength model yields (von Mises, JH-2, Johnson–Cook): plastic strain
  damage,    // brittle bodies (JH-2) and Johnson–Cook bodies with failure
  thermal,   // bodies that carry a temperature (Johnson–Cook: adiabatic heating)
  nonlocal   // bodies with nonlocal damage (JH-2 with a damage_length): the damage driver
};

struct ParticleStore {
  // --- kinematics
  std::vector<double> x, y;    // position, m
  std::vector<double> vx, vy;  // velocity, m/s
  // --- thermodynamic state
  std::vector<double> mass;  // planar: per unit depth (kg/m); axisymmetric: ring mass (kg)
  std::vector<double> rho;   // density, kg/m3
  std::vector<double> e;     // specific internal energy, J/kg
  std::vector<double> P;     // pressure, Pa (compression positive)
  // --- derived per stage: elastic impedance inputs
  std::vector<double> cL, cS;  // longitudinal and shear sound speed, m/s
  // --- deviatoric stress (Carrier::strength)
  std::vector<double> sxx, syy, sxy, szz;  // szz is S_θθ in axisymmetric scenes
  // --- plastic strain (Carrier::plastic)
  std::vector<double> eps_p;
  // --- JH-2 damage state (Carrier::damage)
  std::vector<double> D, dP, sig_e, sig_e_prev;
  // --- nonlocal damage driver, 1/s (Carrier::nonlocal)
  std::vector<double> damage_driver;
  // --- temperature, K (Carrier::thermal)
  std::vector<double> temperature;
  // --- identity
  std::vector<std::int32_t> body;  // body index into the scene's body list
  std::vector<std::int32_t> id;    // global particle id, stable for the life of a run

  std::size_t n_owned = 0;
  bool has_deviator = false;  // carries Carrier::strength
  bool has_plastic = false;   // carries Carrier::plastic
  bool has_damage = false;    // carries Carrier::damage
  bool has_temperature = false;  // carries Carrier::thermal
  bool has_nonlocal = false;     // carries Carrier::nonlocal

  bool carries(Carrier c) const {
    switch (c) {
      case Carrier::every: return true;
      case Carrier::strength: return has_deviator;
      case Carrier::plastic: return has_plastic;
      case Carrier::damage: return has_damage;
      case Carrier::thermal: return has_temperature;
      case Carrier::nonlocal: return has_nonlocal;
    }
    return false;
  }

  std::size_t size() const { return x.size(); }
  std::size_t n_halo() const { return size() - n_owned; }

  /// Resize every carried array to n owned particles (zeroed), no halo.
  void resize_owned(std::size_t n);
  /// Drop the halo rows: shrink every array to n_owned.
  void clear_halo();
  /// Append a halo row: a copy of row `k` of `from` (every carried field, body and id).
  std::size_t add_halo(const ParticleStore& from, std::size_t k);
  /// Make this store's owned arrays a copy of src's owned particles (no halo), reusing
  /// this store's allocations: the integrator's committed-state snapshot.
  void copy_owned_from(const ParticleStore& src);
  /// Carry the same optional fields as `other` (its has_* flags; allocates nothing).
  void carry_like(const ParticleStore& other) {
    has_deviator = other.has_deviator;
    has_plastic = other.has_plastic;
    has_damage = other.has_damage;
    has_temperature = other.has_temperature;
    has_nonlocal = other.has_nonlocal;
  }
  /// Bytes held by the arrays (for `shard check` and the benchmark).
  std::size_t bytes() const;
};

}  // namespace shard
