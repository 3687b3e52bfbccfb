// Material: an EOS and a strength model chosen from MaterialParams (material.hpp).
#include "shard/materials/material.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "shard/materials/deviator.hpp"
#include "shard/materials/eos.hpp"
#include "shard/materials/jaumann.hpp"
#include "shard/materials/jh2_elastic_pack.hpp"
#include "shard/materials/jh2_strength.hpp"
#include "shard/materials/johnson_cook.hpp"
#include "shard/materials/strength.hpp"

namespace shard {

using StrengthModel =
    std::variant<NoStrength, ElasticStrength, VonMisesStrength, Jh2Strength, JohnsonCookStrength>;

namespace {
StrengthModel make_strength(const MaterialParams& p) {
  switch (p.strength) {
    case StrengthKind::none: return NoStrength{};
    case StrengthKind::elastic: return ElasticStrength{};
    case StrengthKind::von_mises: return VonMisesStrength{p.G, p.yield};
    case StrengthKind::jh2: return Jh2Strength(p, p.eos == EosKind::jh2_polynomial);
    case StrengthKind::johnson_cook: return JohnsonCookStrength(p);
  }
  throw std::invalid_argument("unknown strength kind");
}
}  // namespace

struct Material::Models {
  EosModel eos;
  StrengthModel strength;
  std::optional<Jh2ElasticPack> elastic_pack;  // JH-2 + JH-2 polynomial, local damage only

  explicit Models(const MaterialParams& p) : eos(make_eos(p)), strength(make_strength(p)) {
    const auto* jh2 = std::get_if<Jh2Strength>(&strength);
    const auto* poly = std::get_if<Jh2PolynomialEos>(&eos);
    if (jh2 && poly && !(p.damage_length > 0.0)) elastic_pack.emplace(*jh2, *poly);
  }
};

Material::Material(MaterialParams params)
    : params_(std::move(params)), models_(std::make_unique<Models>(params_)) {}

Material::~Material() = default;
Material::Material(Material&&) noexcept = default;
Material& Material::operator=(Material&&) noexcept = default;
Material::Material(const Material& o)
    : params_(o.params_), models_(std::make_unique<Models>(*o.models_)) {}
Material& Material::operator=(const Material& o) {
  if (this != &o) {
    params_ = o.params_;
    models_ = std::make_unique<Models>(*o.models_);
  }
  return *this;
}

double Material::pressure(double rho, double e, double dP) const {
  return pressure(rho, e, dP, 0.0);
}

double Material::pressure(double rho, double e, double dP, double D) const {
  if (const auto* jh2 = std::get_if<Jh2Strength>(&models_->strength))
    return jh2->pressure(models_->eos, rho, e, dP, D);
  return eos_pressure(models_->eos, rho, e, dP, D);
}

double Material::bulk_modulus(double rho, double e) const {
  return eos_bulk_modulus(models_->eos, rho, e);
}

// Expanded states (ρ < ρ0) take the speeds of the solid at ρ0 (docs/method.md, "Sound speed
// of expanded material"): the particle is solid plus opened cracks and voids, and waves run
// through the solid, not faster than in it.
double Material::longitudinal_speed(double rho, double e) const {
  const double rho0 = params_.rho0;
  if (rho < rho0) return std::sqrt((bulk_modulus(rho0, e) + 4.0 / 3.0 * shear_modulus()) / rho0);
  return std::sqrt((bulk_modulus(rho, e) + 4.0 / 3.0 * shear_modulus()) / rho);
}

double Material::shear_speed(double rho) const {
  return std::sqrt(shear_modulus() / std::max(rho, params_.rho0));
}

void Material::update(const PointState& old, const StrainRate& d, double dt, double rho_new,
                      double e_new, Jh2Update mode, PointState& out,
                      const double* nonlocal_driver) const {
  // `old` and `out` may be one state, updated in place: each field of `old` is read before
  // the same field of `out` is written (ρ and e last). In place there is no copy of the whole
  // state, whose block load would wait on the field-by-field stores that just filled it.
  const PointState& o = old;
  if (&out != &old) out = old;  // the fields no model changes

  std::visit(
      [&](const auto& model) {
        using M = std::decay_t<decltype(model)>;
        if constexpr (std::is_same_v<M, NoStrength>) {
          // hydrodynamic body: the deviator is never formed (method.md §6)
          out.S = Deviator{};
          out.P = eos_pressure(models_->eos, rho_new, e_new, 0.0, 0.0);
        } else {
          // method.md §7 steps 1–2: elastic trial over the 3D deviator, no rotation yet
          const Deviator trial = elastic_trial(o.S, d, params_.G, dt);
          if constexpr (std::is_same_v<M, Jh2Strength>) {
            Jh2Result r;
            try {
              r = model.update(o, trial, equivalent_strain_rate(d), dt, rho_new, e_new,
                               models_->eos, mode,
                               params_.damage_length > 0.0 ? nonlocal_driver : nullptr);
            } catch (const std::runtime_error& err) {
              throw std::runtime_error("material '" + params_.name + "': " + err.what());
            }
            out.S = r.S;
            out.P = r.P;
            out.D = r.D;
            out.dP = r.dP;
            out.eps_p = o.eps_p + r.deps_p;
            out.sig_e_prev = o.sig_e;  // shift σ_eⁿ → σ_eⁿ⁻¹ (Table 1 step 5)
            out.sig_e = r.sig_e;
            out.damage_driver = r.driver;
          } else if constexpr (std::is_same_v<M, JohnsonCookStrength>) {
            const JcResult r = model.update(o, trial, dt, rho_new);
            out.S = r.S;
            out.eps_p = o.eps_p + r.deps_p;
            out.temperature = r.temperature;
            out.D = r.D;
            out.sig_e = equivalent_stress(r.S);
            out.P = eos_pressure(models_->eos, rho_new, e_new, 0.0, 0.0);
            if (out.D >= 1.0) out.P = std::max(out.P, 0.0);  // failed metal: no tension
          } else {
            // elastic: no return; von Mises: radial return to Y (method.md §6)
            const ReturnResult r = model.apply(trial);
            out.S = r.S;
            // ε_p is also accumulated for von Mises (the plastic_strain output field)
            out.eps_p = o.eps_p + r.deps_p;
            out.P = eos_pressure(models_->eos, rho_new, e_new, 0.0, 0.0);
          }
          // method.md §6 / §7 step 12: Jaumann rotation after the return (Wilkins); the exact
          // rotation keeps S traceless and σ_e unchanged.
          out.S = jaumann_rotate(out.S, d.spin, dt);
        }
      },
      models_->strength);
  out.rho = rho_new;
  out.e = e_new;
}

const Jh2ElasticPack* Material::elastic_pack() const {
  return models_->elastic_pack ? &*models_->elastic_pack : nullptr;
}

PointState Material::initial_state(double rho, double e) const {
  PointState s;
  s.rho = rho;
  s.e = e;
  s.P = pressure(rho, e, 0.0, 0.0);
  if (has_temperature()) s.temperature = params_.T_room;
  return s;
}

}  // namespace shard
