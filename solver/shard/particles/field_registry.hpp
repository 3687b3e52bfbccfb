#pragma once
// The one list of per-particle fields. Each field of the particle store is declared here
// once — name, SI unit, which bodies carry it, whether it is restartable state, whether a
// neighbour reads it — and everything that handles fields iterates this list: the store's
// allocation and copies, halo copies, HDF5 checkpoints. The output quantities (VTU point
// arrays, `[output].fields`, the Python run loader's defaults via `shard fields --json`) are
// declared below it, each computed from store fields.
//
// Adding a store field: a member in ParticleStore and one line in kStoreFields.
// Adding an output quantity: one line in kOutputFields (and its fill function).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shard/core/types.hpp"
#include "shard/particles/particle_store.hpp"

namespace shard {

/// A store field as the registry describes it.
struct StoreField {
  std::string_view name;                  // checkpoint dataset name
  std::vector<double> ParticleStore::*member;
  std::string_view unit;                  // SI unit ("1" = dimensionless)
  Carrier carrier;                        // which bodies have it (particle_store.hpp)
  bool state;                             // restartable state: written to checkpoints
  bool halo;                              // read on neighbours: halo copies carry it
  std::string_view meaning;
};

/// Units of the per-particle mass depend on the geometry (method.md §2): per unit depth in
/// planar scenes, the whole ring in axisymmetric ones.
inline std::string_view mass_unit(Geometry g) { return g == Geometry::planar ? "kg/m" : "kg"; }

// halo = what the pair-input packing reads (interaction/pair_inputs.hpp): position,
// velocity, mass and density (volume), pressure and deviator (traction), the sound speeds
// (impedances), and D (a fully failed pair carries no tension); and the damage driver, which
// the nonlocal damage average reads on neighbours (interaction/nonlocal_average.hpp).
inline constexpr StoreField kStoreFields[] = {
    {"x", &ParticleStore::x, "m", Carrier::every, true, true, "position along x (the axis in axisymmetric scenes)"},
    {"y", &ParticleStore::y, "m", Carrier::every, true, true, "position along y (the radius in axisymmetric scenes)"},
    {"vx", &ParticleStore::vx, "m/s", Carrier::every, true, true, "velocity, x component"},
    {"vy", &ParticleStore::vy, "m/s", Carrier::every, true, true, "velocity, y component"},
    {"mass", &ParticleStore::mass, "kg/m", Carrier::every, true, true, "mass (per unit depth planar, ring mass axisymmetric)"},
    {"rho", &ParticleStore::rho, "kg/m3", Carrier::every, true, true, "density"},
    {"e", &ParticleStore::e, "J/kg", Carrier::every, true, false, "specific internal energy"},
    {"P", &ParticleStore::P, "Pa", Carrier::every, true, true, "pressure, compression positive"},
    {"cL", &ParticleStore::cL, "m/s", Carrier::every, true, true, "longitudinal sound speed of the elastic material"},
    {"cS", &ParticleStore::cS, "m/s", Carrier::every, true, true, "shear sound speed"},
    {"sxx", &ParticleStore::sxx, "Pa", Carrier::strength, true, true, "deviatoric stress S_xx"},
    {"syy", &ParticleStore::syy, "Pa", Carrier::strength, true, true, "deviatoric stress S_yy"},
    {"sxy", &ParticleStore::sxy, "Pa", Carrier::strength, true, true, "deviatoric stress S_xy"},
    {"szz", &ParticleStore::szz, "Pa", Carrier::strength, true, false, "deviatoric stress S_zz (planar) or S_θθ (axisymmetric)"},
    {"eps_p", &ParticleStore::eps_p, "1", Carrier::plastic, true, false, "accumulated equivalent plastic strain"},
    {"D", &ParticleStore::D, "1", Carrier::damage, true, true, "damage, 0 intact ... 1 failed"},
    {"dP", &ParticleStore::dP, "Pa", Carrier::damage, true, false, "JH-2 bulking pressure ΔP"},
    {"sig_e", &ParticleStore::sig_e, "Pa", Carrier::damage, true, false, "JH-2 post-return equivalent stress of the last step"},
    {"sig_e_prev", &ParticleStore::sig_e_prev, "Pa", Carrier::damage, true, false, "JH-2 equivalent stress of the step before"},
    {"damage_driver", &ParticleStore::damage_driver, "1/s", Carrier::nonlocal, true, true, "JH-2 plastic strain rate of the last step, the nonlocal damage driver (read on neighbours by the nonlocal average)"},
    {"temperature", &ParticleStore::temperature, "K", Carrier::thermal, true, false, "temperature (Johnson–Cook adiabatic heating)"},
};

/// The identity fields (int32, every particle, state, carried by halo copies).
struct IdentityField {
  std::string_view name;
  std::vector<std::int32_t> ParticleStore::*member;
  std::string_view meaning;
};
inline constexpr IdentityField kIdentityFields[] = {
    {"body", &ParticleStore::body, "body index into the case's body list"},
    {"id", &ParticleStore::id, "global particle id, stable for the life of a run"},
};

/// Apply f(field, array) to every store field the store carries.
template <class Store, class F>
void for_each_carried_field(Store& s, F&& f) {
  for (const StoreField& d : kStoreFields)
    if (s.carries(d.carrier)) f(d, s.*(d.member));
}

// ---------------------------------------------------------------------------------------
// Output quantities (VTU point arrays; interface.md `[output].fields`).

enum class OutputType : std::uint8_t { float64, int32 };

/// What an output quantity is computed from besides the store.
struct OutputContext {
  const ParticleStore& store;
  std::span<const std::int32_t> body_material;  // body index -> material index
};

struct OutputField {
  std::string_view name;
  int components;
  OutputType type;
  std::string_view unit;  // SI; "mass" uses mass_unit()
  Carrier carrier;        // written as zeros where the store does not carry it
  bool is_default;        // part of the default `[output].fields`
  std::string_view meaning;
  /// Component names (empty: VTK's defaults), comma separated.
  std::string_view component_names;
  /// Fill `out[0 .. components)` for particle i (ints as doubles; the writer converts).
  void (*fill)(const OutputContext&, std::size_t i, double* out);
};

namespace output_fill {
inline double at(const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0; }
inline void damage(const OutputContext& c, std::size_t i, double* o) { o[0] = at(c.store.D, i); }
inline void velocity(const OutputContext& c, std::size_t i, double* o) {
  o[0] = c.store.vx[i];
  o[1] = c.store.vy[i];
  o[2] = 0.0;
}
inline void pressure(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.P[i]; }
inline void density(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.rho[i]; }
/// Deviator S as a 6-component symmetric tensor in VTK order XX, YY, ZZ, XY, YZ, XZ.
inline void deviator(const OutputContext& c, std::size_t i, double* o) {
  const ParticleStore& s = c.store;
  o[0] = at(s.sxx, i);
  o[1] = at(s.syy, i);
  o[2] = at(s.szz, i);
  o[3] = at(s.sxy, i);
  o[4] = o[5] = 0.0;
}
/// Cauchy stress σ = −P I + S (tension positive), VTK order; ZZ is σ_zz or the hoop σ_θθ.
inline void stress(const OutputContext& c, std::size_t i, double* o) {
  deviator(c, i, o);
  const double P = c.store.P[i];
  o[0] -= P;
  o[1] -= P;
  o[2] -= P;
}
inline void plastic_strain(const OutputContext& c, std::size_t i, double* o) { o[0] = at(c.store.eps_p, i); }
inline void material(const OutputContext& c, std::size_t i, double* o) {
  const std::int32_t b = c.store.body[i];
  o[0] = b >= 0 && static_cast<std::size_t>(b) < c.body_material.size()
             ? c.body_material[static_cast<std::size_t>(b)]
             : -1;
}
inline void body(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.body[i]; }
inline void id(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.id[i]; }
inline void internal_energy(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.e[i]; }
inline void mass(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.mass[i]; }
inline void bulking_pressure(const OutputContext& c, std::size_t i, double* o) { o[0] = at(c.store.dP, i); }
inline void sound_speed(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.cL[i]; }
inline void shear_sound_speed(const OutputContext& c, std::size_t i, double* o) { o[0] = c.store.cS[i]; }
inline void temperature(const OutputContext& c, std::size_t i, double* o) { o[0] = at(c.store.temperature, i); }
inline void damage_driver(const OutputContext& c, std::size_t i, double* o) { o[0] = at(c.store.damage_driver, i); }
}  // namespace output_fill

inline constexpr std::string_view kTensorComponents = "XX,YY,ZZ,XY,YZ,XZ";

inline constexpr OutputField kOutputFields[] = {
    {"D", 1, OutputType::float64, "1", Carrier::damage, true, "damage, 0 intact ... 1 failed", "", output_fill::damage},
    {"velocity", 3, OutputType::float64, "m/s", Carrier::every, true, "velocity (vx, vy, 0)", "", output_fill::velocity},
    {"pressure", 1, OutputType::float64, "Pa", Carrier::every, true, "pressure, compression positive", "", output_fill::pressure},
    {"density", 1, OutputType::float64, "kg/m3", Carrier::every, true, "density", "", output_fill::density},
    {"stress", 6, OutputType::float64, "Pa", Carrier::every, true,
     "Cauchy stress -P I + S, tension positive; ZZ is the hoop stress in axisymmetric scenes",
     kTensorComponents, output_fill::stress},
    {"plastic_strain", 1, OutputType::float64, "1", Carrier::plastic, true,
     "accumulated equivalent plastic strain", "", output_fill::plastic_strain},
    {"material", 1, OutputType::int32, "1", Carrier::every, true,
     "material index (names in the MATERIAL_NAMES field data)", "", output_fill::material},
    {"body", 1, OutputType::int32, "1", Carrier::every, true,
     "body index (names in the BODY_NAMES field data)", "", output_fill::body},
    {"id", 1, OutputType::int32, "1", Carrier::every, false,
     "global particle id (always written)", "", output_fill::id},
    {"deviatoric_stress", 6, OutputType::float64, "Pa", Carrier::strength, false,
     "deviatoric stress S; ZZ is S_θθ in axisymmetric scenes", kTensorComponents, output_fill::deviator},
    {"internal_energy", 1, OutputType::float64, "J/kg", Carrier::every, false,
     "specific internal energy", "", output_fill::internal_energy},
    {"mass", 1, OutputType::float64, "kg/m", Carrier::every, false,
     "mass (kg/m planar, ring mass in kg axisymmetric)", "", output_fill::mass},
    {"bulking_pressure", 1, OutputType::float64, "Pa", Carrier::damage, false,
     "JH-2 bulking pressure", "", output_fill::bulking_pressure},
    {"sound_speed", 1, OutputType::float64, "m/s", Carrier::every, false,
     "longitudinal sound speed c_L", "", output_fill::sound_speed},
    {"shear_sound_speed", 1, OutputType::float64, "m/s", Carrier::every, false,
     "shear sound speed c_S", "", output_fill::shear_sound_speed},
    {"temperature", 1, OutputType::float64, "K", Carrier::thermal, false,
     "temperature (Johnson–Cook bodies; 0 elsewhere)", "", output_fill::temperature},
    {"damage_driver", 1, OutputType::float64, "1/s", Carrier::nonlocal, false,
     "JH-2 plastic strain rate of the last step: the nonlocal damage driver (0 in local runs)",
     "", output_fill::damage_driver},
};

/// The output quantity called `name`, or null.
inline const OutputField* find_output_field(std::string_view name) {
  for (const OutputField& f : kOutputFields)
    if (f.name == name) return &f;
  return nullptr;
}

/// The unit of an output quantity in a scene of geometry g.
inline std::string_view output_unit(const OutputField& f, Geometry g) {
  return f.name == "mass" ? mass_unit(g) : f.unit;
}

/// The default `[output].fields`, in registry order ("id" is always written besides).
inline std::vector<std::string> default_output_fields() {
  std::vector<std::string> v;
  for (const OutputField& f : kOutputFields)
    if (f.is_default) v.emplace_back(f.name);
  return v;
}
/// Every name `[output].fields` accepts, in registry order.
inline std::vector<std::string> known_output_fields() {
  std::vector<std::string> v;
  for (const OutputField& f : kOutputFields) v.emplace_back(f.name);
  return v;
}

}  // namespace shard
