// One stage's update of the owned particles (advance_state.hpp).
#include "shard/integration/advance_state.hpp"

#include <algorithm>
#include <cstdint>
#include <exception>

#include "shard/integration/time_step.hpp"
#include "shard/interaction/rates.hpp"
#include "shard/materials/jh2_elastic_pack.hpp"
#include "shard/simd/pack.hpp"

namespace shard {

namespace {

/// Gather the committed state of particle k into a PointState.
PointState gather(const ParticleStore& s, std::size_t k) {
  PointState p;
  p.rho = s.rho[k];
  p.e = s.e[k];
  p.P = s.P[k];
  if (s.has_deviator) p.S = {s.sxx[k], s.syy[k], s.sxy[k], s.szz[k]};
  if (s.has_plastic) p.eps_p = s.eps_p[k];
  if (s.has_damage) {
    p.D = s.D[k];
    p.dP = s.dP[k];
    p.sig_e = s.sig_e[k];
    p.sig_e_prev = s.sig_e_prev[k];
  }
  if (s.has_nonlocal) p.damage_driver = s.damage_driver[k];
  if (s.has_temperature) p.temperature = s.temperature[k];
  return p;
}

void scatter(ParticleStore& s, std::size_t k, const PointState& p) {
  s.P[k] = p.P;
  if (s.has_deviator) {
    s.sxx[k] = p.S.xx;
    s.syy[k] = p.S.yy;
    s.sxy[k] = p.S.xy;
    s.szz[k] = p.S.zz;
  }
  if (s.has_plastic) s.eps_p[k] = p.eps_p;
  if (s.has_damage) {
    s.D[k] = p.D;
    s.dP[k] = p.dP;
    s.sig_e[k] = p.sig_e;
    s.sig_e_prev[k] = p.sig_e_prev;
  }
  if (s.has_nonlocal) s.damage_driver[k] = p.damage_driver;
  if (s.has_temperature) s.temperature[k] = p.temperature;
}

/// Rows [k, k + W) of the store's and the rates' arrays as packs.
template <int W>
struct RowsAt {
  std::size_t k;
  simd::Pack<W> operator()(const std::vector<double>& v) const { return simd::Pack<W>::load(&v[k]); }
  void put(std::vector<double>& v, simd::Pack<W> x) const { x.store(&v[k]); }
};

/// Velocity and energy of rows [k, k + W) over dt, and their Padé density from the stage
/// state's ρ (method.md §8): one source for the scalar rows (W = 1) and the packs. The pair
/// forces work at the mean of the old and new velocities, de/dt = power − a_pair·v̄ + de_hoop
/// (the exact discrete energy balance, rates.hpp).
template <int W>
struct Advanced {
  simd::Pack<W> rho, e;
};
template <int W>
Advanced<W> advance_motion(ParticleStore& s, const ParticleStore& n, const Rates& r, double dt,
                           std::size_t k) {
  using R = simd::Pack<W>;
  const RowsAt<W> at{k};
  const R span(dt);
  const R eps = R(-dt) * at(r.drho) / at(s.rho);  // ε from the stage state's ρ
  const R rho = pade_density(at(n.rho), eps);
  const R ax = at(r.ax), ay = at(r.ay);  // the pair forces; with the hoop terms, the total
  const bool hoop = !r.hx.empty();
  const R vx0 = at(n.vx), vy0 = at(n.vy);
  const R vx1 = vx0 + span * (hoop ? ax + at(r.hx) : ax);
  const R vy1 = vy0 + span * (hoop ? ay + at(r.hy) : ay);
  const R vmx = R(0.5) * (vx0 + vx1), vmy = R(0.5) * (vy0 + vy1);
  R rate = at(r.power) - (ax * vmx + ay * vmy);
  if (!r.de_hoop.empty()) rate = rate + at(r.de_hoop);
  const R e = at(n.e) + span * rate;
  at.put(s.vx, vx1);
  at.put(s.vy, vy1);
  at.put(s.rho, rho);
  at.put(s.e, e);
  return {rho, e};
}

/// The constitutive update of row k at its new ρ and e, one point at a time.
void update_point(ParticleStore& s, const ParticleStore& n, const Rates& r, double dt,
                  const Material& m, Jh2Update mode, const std::vector<double>* q_bar,
                  std::size_t k, double rho, double e) {
  PointState st = gather(n, k);  // updated in place (Material::update)
  const bool nonlocal = q_bar && m.damage_length() > 0.0;
  m.update(st, r.strain_rate(k), dt, rho, e, mode, st, nonlocal ? &(*q_bar)[k] : nullptr);
  scatter(s, k, st);
  s.cL[k] = m.longitudinal_speed(rho, e);
  s.cS[k] = m.shear_speed(rho);
}

using Lanes = simd::Wide;
constexpr int kLanes = simd::kWidth;

/// Rows [k, k + kLanes) of one material with an elastic pack: advance_motion and the
/// explicit JH-2 update on packs, the same operations as row by row; the rows whose step is
/// not elastic then go through update_point.
void advance_lanes(ParticleStore& s, const ParticleStore& n, const Rates& r, double dt,
                   const Material& m, const Jh2ElasticPack& pack, std::size_t k) {
  const RowsAt<kLanes> at{k};
  const auto [rho, e] = advance_motion<kLanes>(s, n, r, dt, k);
  Jh2Lanes<kLanes> x{at(n.sxx), at(n.syy), at(n.sxy), at(n.szz), at(n.P),
                     at(n.D),   at(n.dP),  at(n.sig_e)};
  const Lanes lxy = at(r.Lxy), lyx = at(r.Lyx);
  const StrainRateLanes<kLanes> d{at(r.Lxx), at(r.Lyy), Lanes(0.5) * (lxy + lyx), at(r.Lzz),
                                  Lanes(0.5) * (lxy - lyx)};  // Rates::strain_rate
  const int elastic = pack.step(x, d, dt, rho).bits();
  at.put(s.sxx, x.sxx);
  at.put(s.syy, x.syy);
  at.put(s.sxy, x.sxy);
  at.put(s.szz, x.szz);
  at.put(s.P, x.P);
  at.put(s.sig_e, x.sig_e);
  at.put(s.sig_e_prev, at(n.sig_e));
  at.put(s.D, at(n.D));
  at.put(s.dP, at(n.dP));
  if (s.has_plastic) at.put(s.eps_p, at(n.eps_p) + Lanes(0.0));  // ε_p + Δε_p, Δε_p = 0
  if (s.has_nonlocal) at.put(s.damage_driver, Lanes(0.0));
  if (s.has_temperature) at.put(s.temperature, at(n.temperature));
  Lanes cL, cS;
  pack.speeds(rho, cL, cS);
  at.put(s.cL, cL);
  at.put(s.cS, cS);
  if (elastic == (1 << kLanes) - 1) return;
  for (int l = 0; l < kLanes; ++l)
    if (!(elastic >> l & 1))
      update_point(s, n, r, dt, m, Jh2Update::explicit_lagged, nullptr, k + l, rho.lane(l),
                   e.lane(l));
}

}  // namespace

void advance_state(ParticleStore& s, const ParticleStore& n, const Rates& r, double dt,
                   const std::vector<Material>& mats, Jh2Update mode,
                   const std::vector<double>* q_bar, PassWidth width) {
  std::exception_ptr error;
  const std::size_t no = s.n_owned;
  const std::size_t blocks = (no + kLanes - 1) / kLanes;
  const bool packs = width == PassWidth::simd && mode == Jh2Update::explicit_lagged &&
                     s.has_deviator && s.has_damage;
  // One static loop over all owned rows, each with its body's material: the same split
  // between threads as the passes that wrote the rates and the state. A loop per body splits
  // each body in halves instead, and every thread then reads rows the other core has just
  // written, a cache-line transfer per row that made this update as slow on 2 threads as on 1.
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t k0 = b * kLanes, k1 = std::min(no, k0 + kLanes);
    // Exceptions must not cross the OpenMP region: keep the first and rethrow after it.
    try {
      const std::int32_t body = s.body[k0];
      const Material& m0 = mats[static_cast<std::size_t>(body)];
      if (packs && k1 - k0 == kLanes && m0.elastic_pack()) {
        bool one_body = true;
        for (std::size_t k = k0 + 1; k < k1; ++k) one_body = one_body && s.body[k] == body;
        if (one_body) {
          advance_lanes(s, n, r, dt, m0, *m0.elastic_pack(), k0);
          continue;
        }
      }
      for (std::size_t k = k0; k < k1; ++k) {
        const Material& m = mats[static_cast<std::size_t>(s.body[k])];
        const Advanced<1> a = advance_motion<1>(s, n, r, dt, k);
        update_point(s, n, r, dt, m, mode, q_bar, k, a.rho.lane(0), a.e.lane(0));
      }
    } catch (...) {
#pragma omp critical
      if (!error) error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace shard
