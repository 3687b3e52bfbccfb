#include "shard/materials/jh2_strength.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "shard/materials/deviator.hpp"

namespace shard {

namespace {

struct RootSearch {
  double x = 0, fx = 0;  // the last point and its value
  int evaluations = 0;
  bool converged = false;
};

/// Bracketed Illinois (modified regula falsi) search for a root of f between a and b, whose
/// values fa, fb have opposite signs: stops once |f(c)| or the bracket is within tol(c), or
/// after max_evaluations.
template <class F, class Tol>
RootSearch illinois(F&& f, double a, double fa, double b, double fb, Tol&& tol, int max_evaluations) {
  RootSearch r;
  for (int k = 1; k <= max_evaluations; ++k) {
    r.evaluations = k;
    double c = b - fb * (b - a) / (fb - fa);
    if (!(c > std::min(a, b) && c < std::max(a, b))) c = 0.5 * (a + b);
    const double fc = f(c);
    r.x = c;
    r.fx = fc;
    if (std::abs(fc) <= tol(c) || std::abs(b - a) <= tol(c)) {
      r.converged = true;
      return r;
    }
    if (fc * fb < 0.0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;  // Illinois modification
    }
    b = c;
    fb = fc;
  }
  return r;
}

}  // namespace

Jh2Strength::Jh2Strength(const MaterialParams& p, bool bulking)
    : G_(p.G),
      P_HEL_(p.P_HEL),
      sigma_HEL_(p.sigma_HEL > 0.0 ? p.sigma_HEL : 1.5 * (p.HEL - p.P_HEL)),
      Tstar_(p.P_HEL > 0.0 ? p.T / p.P_HEL : 0.0),
      T_(p.T),
      A_(p.A),
      N_(p.N),
      C_(p.C),
      B_(p.B),
      M_(p.M),
      sfmax_(p.sigma_fmax),
      D1_(p.D1),
      D2_(p.D2),
      eps0_(p.eps0),
      K1_(p.K1),
      beta_(p.beta),
      rho0_(p.rho0),
      rate_limit_(p.damage_rate_limit),
      bulking_(bulking && p.K1 > 0.0) {
  auto need = [&](double v, const char* what) {
    if (!(v > 0.0)) {
      std::ostringstream msg;
      msg << "JH-2 material '" << p.name << "': " << what << " must be positive (got " << v
          << ")";
      throw std::invalid_argument(msg.str());
    }
  };
  need(G_, "G");
  need(P_HEL_, "P_HEL");
  need(sigma_HEL_, "sigma_HEL (or HEL > P_HEL)");
  need(eps0_, "eps0");
  need(rho0_, "rho0");
  if (!(D1_ >= 0.0) || !(rate_limit_ >= 0.0) || !(p.damage_length >= 0.0)) {
    std::ostringstream msg;
    msg << "JH-2 material '" << p.name
        << "': D1, damage_rate_limit and damage_length must not be negative";
    throw std::invalid_argument(msg.str());
  }
}

double Jh2Strength::rate_factor(double eps_rate) const {
  const double r = eps_rate / eps0_;
  return 1.0 + C_ * (r > 1.0 ? std::log(r) : 0.0);  // method.md §7 step 4
}

// Each surface written once (steps 6, 8, 9), guarded where its pow() would be undefined.
double Jh2Strength::intact_strength(double P, double rf) const {
  const double pt = P / P_HEL_ + Tstar_;
  return pt > 0.0 ? sigma_HEL_ * A_ * std::pow(pt, N_) * rf : 0.0;  // step 8
}
double Jh2Strength::fractured_strength(double P, double rf) const {
  const double Ps = P / P_HEL_;
  return Ps > 0.0 ? sigma_HEL_ * std::min(B_ * std::pow(Ps, M_) * rf, sfmax_) : 0.0;  // step 9
}
double Jh2Strength::failure_strain(double P) const {
  const double pt = P / P_HEL_ + Tstar_;
  return pt > 0.0 ? D1_ * std::pow(pt, D2_) : 0.0;  // step 6
}

Jh2Surfaces Jh2Strength::surfaces(double P, double rf) const {
  Jh2Surfaces s;
  s.sigma_i = intact_strength(P, rf);
  s.eps_f = failure_strain(P);
  s.sigma_f = fractured_strength(P, rf);
  s.fails = !(P / P_HEL_ + Tstar_ > 0.0);
  return s;
}

double Jh2Strength::damage(const Jh2Surfaces& s, double D_old, double deps) const {
  if (s.fails) return 1.0;                                      // step 6: tension
  if (!(s.eps_f > 0.0)) return deps > 0.0 ? 1.0 : D_old;        // D1 = 0: ε_p^f = 0
  return std::min(1.0, D_old + deps / s.eps_f);                 // step 7
}

double Jh2Strength::nonlocal_damage(const Jh2Surfaces& s, double D_old, double q_bar,
                                    double dt) const {
  return std::clamp(rate_limited(damage(s, D_old, dt * q_bar), D_old, dt), D_old, 1.0);
}

double Jh2Strength::elastic_energy(const Jh2Surfaces& s, double D) const {
  const double se = s.at(D);
  return se * se / (6.0 * G_);  // step 13
}

double Jh2Strength::bulking_pressure(double dP_old, double mu, double dU) const {
  if (!(dU > 0.0) || !bulking_) return dP_old;
  // step 14: −K1 μ + √(a² + q) = ΔPⁿ + (√(a² + q) − a), a = K1 μ + ΔPⁿ, q = 2 β K1 ΔU
  const double a = K1_ * mu + dP_old;
  const double q = 2.0 * beta_ * K1_ * dU;
  const double r = std::sqrt(a * a + q);
  const double inc = a >= 0.0 ? q / (r + a) : r - a;
  return dP_old + inc;
}

double Jh2Strength::pressure(const EosModel& eos, double rho, double e, double dP,
                             double D) const {
  // step 15; the JH-2 tensile limit applies whatever EOS the material uses
  return std::max(eos_pressure(eos, rho, e, bulking_ ? dP : 0.0, D), tensile_floor(D));
}

Jh2Result Jh2Strength::update(const PointState& old, const Deviator& trial, double eps_rate,
                              double dt, double rho, double e, const EosModel& eos,
                              Jh2Update mode, const double* q_bar) const {
  const double sig_trial = equivalent_stress(trial);  // step 3
  if (mode == Jh2Update::explicit_lagged)
    return update_explicit(old, trial, sig_trial, eps_rate, dt, rho, e, eos, q_bar);
  return update_iterative(old, trial, sig_trial, eps_rate, dt, rho, e, eos, q_bar);
}

Jh2Result Jh2Strength::finish(const PointState& old, const Deviator& trial, double sig_trial,
                              const Jh2Surfaces& s, double D, double rho, double e,
                              const EosModel& eos) const {
  Jh2Result r;
  r.D = D;
  const double target = std::max(0.0, s.at(D));  // step 10
  if (sig_trial > target) {                      // step 11: radial return
    r.S = sig_trial > 0.0 ? scaled(trial, target / sig_trial) : trial;
    r.sig_e = target;
  } else {
    r.S = trial;
    r.sig_e = sig_trial;
  }
  const double dU = elastic_energy(s, old.D) - elastic_energy(s, D);  // step 13
  r.dP = bulking_pressure(old.dP, rho / rho0_ - 1.0, dU);             // step 14
  r.P = pressure(eos, rho, e, r.dP, D);                               // step 15
  return r;
}

// --- explicit: Table 1 as written -----------------------------------------------------------

Jh2Result Jh2Strength::update_explicit(const PointState& old, const Deviator& trial,
                                       double sig_trial, double eps_rate, double dt, double rho,
                                       double e, const EosModel& eos,
                                       const double* q_bar) const {
  const double rf = rate_factor(eps_rate);
  // Steps 6, 8, 9 with Pⁿ (lagged), computing only what this point needs (one pow() for an
  // intact point): σ_i unless it has failed, σ_f once damaged, ε_p^f when it yields.
  Jh2Surfaces s;
  if (old.D < 1.0) s.sigma_i = intact_strength(old.P, rf);
  if (old.D > 0.0) s.sigma_f = fractured_strength(old.P, rf);
  s.fails = !(old.P / P_HEL_ + Tstar_ > 0.0) || on_tensile_floor(old.P, old.D);
  // step 5, lagged on σ_e; zero while the trial is inside the current surface, never < 0
  double deps = 0.0;
  if (sig_trial > s.at(old.D))
    deps = std::max(0.0, dt * eps_rate - (old.sig_e - old.sig_e_prev) / (3.0 * G_));
  if (deps > 0.0 || (q_bar && *q_bar > 0.0)) s.eps_f = failure_strain(old.P);
  double D;
  if (q_bar) {
    D = nonlocal_damage(s, old.D, *q_bar, dt);  // step 7 with the averaged Δε_p
  } else {
    D = rate_limited(damage(s, old.D, deps), old.D, dt);  // steps 6–7, Ḋ ≤ Ḋ_max
    D = std::clamp(D, old.D, 1.0);
  }
  if (old.D == 0.0 && D > 0.0) s.sigma_f = fractured_strength(old.P, rf);  // newly damaged
  Jh2Result r = finish(old, trial, sig_trial, s, D, rho, e, eos);
  r.deps_p = deps;
  if (q_bar) r.driver = deps / dt;
  return r;
}

// --- iterative: steps 5–15 consistent within the step ---------------------------------------

Jh2Result Jh2Strength::update_iterative(const PointState& old, const Deviator& trial,
                                        double sig_trial, double eps_rate, double dt,
                                        double rho, double e, const EosModel& eos,
                                        const double* q_bar) const {
  const double rf = rate_factor(eps_rate);
  const double mu = rho / rho0_ - 1.0;
  const double Dn = old.D;

  // Δε_p of step 5 with σ_e^{n+1} (never negative)
  auto step5 = [&](const Jh2Surfaces& s, double D) {
    const double se_new = std::min(sig_trial, std::max(0.0, s.at(D)));
    return std::max(0.0, dt * eps_rate - (se_new - old.sig_e) / (3.0 * G_));
  };

  // Steps 13–15 for a fixed D: solve p = Φ(p) = P(ρ, ΔP(ΔU(D, p)), D).
  auto Phi = [&](double p, double D) {
    const Jh2Surfaces s = surfaces(p, rf);
    const double dU = elastic_energy(s, Dn) - elastic_energy(s, D);
    return pressure(eos, rho, e, bulking_pressure(old.dP, mu, dU), D);
  };
  auto ptol = [&](double p) { return 1e-10 * std::max(std::abs(p), 1e-6 * P_HEL_); };
  auto fail = [&](const char* what, int iters, double residual) {
    std::ostringstream msg;
    msg.precision(10);
    msg << "JH-2 iterative update did not converge (" << what << " after " << iters
        << " iterations, residual " << residual << "; D^n = " << Dn << ", P^n = " << old.P
        << ", rho = " << rho << ", trial sigma_e = " << sig_trial << ")";
    throw std::runtime_error(msg.str());
  };
  auto solve_pressure = [&](double D, double guess) {
    double p_prev = guess;
    double g_prev = Phi(p_prev, D) - p_prev;
    if (std::abs(g_prev) <= ptol(p_prev)) return p_prev;
    double p = p_prev + g_prev;  // first fixed-point step
    for (int k = 0; k < kMaxInner; ++k) {
      const double g = Phi(p, D) - p;
      if (std::abs(g) <= ptol(p)) return p;
      // secant on g(p) = Φ(p) − p, guarded: fall back to the fixed-point step
      double p_next = p + g;
      const double den = g - g_prev;
      if (den != 0.0) {
        const double sec = p - g * (p - p_prev) / den;
        if (std::isfinite(sec) && std::abs(sec - p) <= 10.0 * std::abs(g)) p_next = sec;
      }
      p_prev = p;
      g_prev = g;
      p = p_next;
    }
    // The secant can cycle where Φ has a kink (the tensile floor) and a slope near 1
    // (bulking in tension, where ΔP enters both branches of the EOS). g = Φ − p is
    // continuous and positive just below the floor −T(1 − D) (Φ ≥ floor); an upper end with
    // g < 0 is found by doubling, and between the two a bracketed Illinois search converges.
    double a = std::min(p, tensile_floor(D)) - ptol(0.0);
    double ga = Phi(a, D) - a;
    double b = std::max(p, 0.0) + P_HEL_;
    double gb = Phi(b, D) - b;
    for (int k = 0; k < 60 && gb > 0.0; ++k) {
      b += 2.0 * (b - a);
      gb = Phi(b, D) - b;
    }
    if (!(ga > 0.0) || !(gb < 0.0)) fail("pressure (no bracket)", kMaxInner, ga);
    const RootSearch root = illinois([&](double x) { return Phi(x, D) - x; }, a, ga, b, gb, ptol, kMaxInner);
    if (!root.converged) fail("pressure", 2 * kMaxInner, root.fx);
    return root.x;
  };

  // (a) elastic predictor
  const double p_tr = pressure(eos, rho, e, old.dP, Dn);
  Jh2Surfaces s_tr = surfaces(p_tr, rf);
  s_tr.fails = s_tr.fails || on_tensile_floor(p_tr, Dn);

  double D = Dn;
  double p = p_tr;
  int iterations = 0;
  if (s_tr.fails || Dn >= 1.0) {
    D = rate_limited(1.0, Dn, dt);  // step 6: instant failure (or already failed)
    p = solve_pressure(D, p_tr);
  } else if (sig_trial > s_tr.at(Dn)) {
    // (c) loading: bracketed Illinois on h(D) (φ ≤ Dⁿ + Ḋ_max Δt with the rate limit, so
    // h(Dⁿ + Ḋ_max Δt) ≤ 0 and the bracket's upper end can stay at 1)
    double p_guess = p_tr;
    auto h = [&](double Dx) {
      p_guess = solve_pressure(Dx, p_guess);
      const Jh2Surfaces s = surfaces(p_guess, rf);
      return rate_limited(damage(s, Dn, step5(s, Dx)), Dn, dt) - Dx;
    };
    auto Dtol = [](double Dx) { return 1e-10 * std::max(Dx, 1e-6); };
    double a = Dn, ha = h(a);
    double b = 1.0, hb = h(b);
    if (!std::isfinite(ha) || !std::isfinite(hb)) fail("damage (non-finite)", 0, ha + hb);
    if (ha <= 0.0) {
      D = Dn;
    } else if (hb >= 0.0) {
      D = 1.0;
    } else {
      const RootSearch root = illinois(h, a, ha, b, hb, Dtol, kMaxOuter);
      iterations = root.evaluations;
      if (!root.converged) fail("damage", kMaxOuter, root.fx);
      D = root.x;
    }
    p = solve_pressure(D, p_guess);
  }
  // (b) elastic: D = Dⁿ, p = p_tr (no bulking change) — falls through with the defaults

  const bool loading = s_tr.fails || sig_trial > s_tr.at(Dn);
  if (q_bar) {
    // Step 7 with the averaged Δε_p sets D^{n+1} (ε_p^f at the local solution's pressure),
    // and steps 13–15 are solved again at that D.
    Jh2Surfaces s_loc = surfaces(p, rf);
    s_loc.fails = s_tr.fails;
    const double D_nl = nonlocal_damage(s_loc, Dn, *q_bar, dt);
    if (D_nl != D) {
      D = D_nl;
      p = solve_pressure(D, p);
    }
  }
  const Jh2Surfaces s = surfaces(p, rf);
  Jh2Result r = finish(old, trial, sig_trial, s, D, rho, e, eos);
  r.deps_p = loading ? step5(s, D) : 0.0;  // step 5: zero inside the current surface
  r.iterations = iterations;
  if (q_bar) r.driver = r.deps_p / dt;  // the point's own plastic strain rate at D^{n+1}
  return r;
}

}  // namespace shard
