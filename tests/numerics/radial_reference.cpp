// The radial Lagrangian reference (radial_reference.hpp).
#include "radial_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace shard::testing {

RadialReference::RadialReference(const RadialMaterial& m, const RadialOptions& o,
                                 const std::function<double(double)>& pressure,
                                 const std::function<double(double)>& velocity)
    : mat_(m), opt_(o) {
  const auto N = static_cast<std::size_t>(o.cells);
  cL_ = std::sqrt((m.K + 4.0 * m.G / 3.0) / m.rho0);
  const double dr = o.radius / o.cells;
  r_.resize(N + 1);
  for (std::size_t i = 0; i <= N; ++i) r_[i] = dr * static_cast<double>(i);
  r_init_ = r_;
  v_.resize(N + 1);
  for (std::size_t i = 1; i <= N; ++i) v_[i] = velocity(r_[i]);
  v_[0] = 0;
  a_.assign(N + 1, 0.0);
  m_.resize(N);
  rc_init_.resize(N);
  rho_.resize(N);
  P_.resize(N);
  Srr_.assign(N, 0.0);
  Stt_.assign(N, 0.0);
  Sxx_.assign(N, 0.0);
  q_.assign(N, 0.0);
  e_.assign(N, 0.0);
  eps_p_.assign(N, 0.0);
  for (std::size_t c = 0; c < N; ++c) {
    rc_init_[c] = 0.5 * (r_[c] + r_[c + 1]);
    P_[c] = pressure(rc_init_[c]);
    rho_[c] = m.rho0 * (1.0 + P_[c] / m.K);
    m_[c] = rho_[c] * 0.5 * (r_[c + 1] * r_[c + 1] - r_[c] * r_[c]);
  }
  node_mass_.assign(N + 1, 0.0);
  for (std::size_t c = 0; c < N; ++c) {
    node_mass_[c] += 0.5 * m_[c];
    node_mass_[c + 1] += 0.5 * m_[c];
  }
  forces();
}

void RadialReference::forces() {
  const std::size_t N = m_.size();
  std::fill(a_.begin(), a_.end(), 0.0);
  // F_i = −∂(Σ_c σ:D V)/∂v_i (header): each cell pushes its two nodes.
  for (std::size_t c = 0; c < N; ++c) {
    const double srr = -P_[c] + Srr_[c] + q_[c], stt = -P_[c] + Stt_[c];
    const double sum = 0.5 * (r_[c + 1] + r_[c]), diff = 0.5 * (r_[c + 1] - r_[c]);
    a_[c + 1] -= srr * sum + stt * diff;
    a_[c] += srr * sum - stt * diff;
  }
  a_[0] = 0;  // the axis node is at rest by symmetry
  for (std::size_t i = 1; i <= N; ++i) a_[i] /= node_mass_[i];
}

void RadialReference::step(double dt) {
  const std::size_t N = m_.size();
  std::vector<double> r_old = r_;
  for (std::size_t i = 1; i <= N; ++i) {
    v_[i] += 0.5 * dt * a_[i];
    r_[i] += dt * v_[i];
  }
  const double twoG = 2.0 * mat_.G;
  for (std::size_t c = 0; c < N; ++c) {
    const double r0 = 0.5 * (r_old[c] + r_[c]), r1 = 0.5 * (r_old[c + 1] + r_[c + 1]);
    const double Drr = (v_[c + 1] - v_[c]) / (r1 - r0);
    const double Dtt = (v_[c + 1] + v_[c]) / (r1 + r0);
    const double V_mid = 0.5 * (r1 * r1 - r0 * r0);
    const double srr_old = -P_[c] + Srr_[c], stt_old = -P_[c] + Stt_[c];
    // Linear EOS at the new volume; hypoelastic deviator over the 3D trace (ε̇_xx = 0).
    const double V_new = 0.5 * (r_[c + 1] * r_[c + 1] - r_[c] * r_[c]);
    rho_[c] = m_[c] / V_new;
    P_[c] = mat_.K * (rho_[c] / mat_.rho0 - 1.0);
    const double tr3 = (Drr + Dtt) / 3.0;
    double srr = Srr_[c] + dt * twoG * (Drr - tr3);
    double stt = Stt_[c] + dt * twoG * (Dtt - tr3);
    double sxx = Sxx_[c] + dt * twoG * (-tr3);
    if (mat_.yield > 0) {
      const double se = std::sqrt(1.5 * (srr * srr + stt * stt + sxx * sxx));
      if (se > mat_.yield) {
        const double f = mat_.yield / se;
        srr *= f;
        stt *= f;
        sxx *= f;
        eps_p_[c] += (se - mat_.yield) / (3.0 * mat_.G);
      }
    }
    Srr_[c] = srr;
    Stt_[c] = stt;
    Sxx_[c] = sxx;
    const double dr = r1 - r0, rho_mid = m_[c] / V_mid;
    double q = opt_.viscosity_linear * rho_mid * cL_ * dr * Drr;
    if (Drr < 0) q -= opt_.viscosity_quadratic * rho_mid * (dr * Drr) * (dr * Drr);
    q_[c] = q;
    // Work on the cell over the step, midpoint stress (σ_xx does no work: D_xx = 0).
    const double srr_mid = 0.5 * (srr_old - P_[c] + srr) + q;
    const double stt_mid = 0.5 * (stt_old - P_[c] + stt);
    e_[c] += dt * V_mid * (srr_mid * Drr + stt_mid * Dtt) / m_[c];
  }
  forces();
  for (std::size_t i = 1; i <= N; ++i) v_[i] += 0.5 * dt * a_[i];
  t_ += dt;
}

void RadialReference::advance_to(double t) {
  const double dr = opt_.radius / opt_.cells;
  const double dt_max = opt_.cfl * dr / cL_;
  while (t_ < t * (1 - 1e-14)) {
    const double remaining = t - t_;
    // Equal steps to t: no sliver of a step at the end.
    const double n = std::ceil(remaining / dt_max);
    step(remaining / n);
  }
}

double RadialReference::cell_value(double r0, const std::vector<double>& f) const {
  const std::size_t N = f.size();
  if (r0 <= rc_init_[0]) return f[0];
  if (r0 >= rc_init_[N - 1]) return f[N - 1];
  const double dr = opt_.radius / opt_.cells;
  const auto c = static_cast<std::size_t>(std::floor(r0 / dr - 0.5));
  const double w = (r0 - rc_init_[c]) / dr;
  return (1 - w) * f[c] + w * f[c + 1];
}

double RadialReference::sigma_rr(double r0) const {
  std::vector<double> s(m_.size());
  for (std::size_t c = 0; c < s.size(); ++c) s[c] = -P_[c] + Srr_[c];
  return cell_value(r0, s);
}

double RadialReference::sigma_tt(double r0) const {
  std::vector<double> s(m_.size());
  for (std::size_t c = 0; c < s.size(); ++c) s[c] = -P_[c] + Stt_[c];
  return cell_value(r0, s);
}

double RadialReference::sigma_xx(double r0) const {
  std::vector<double> s(m_.size());
  for (std::size_t c = 0; c < s.size(); ++c) s[c] = -P_[c] + Sxx_[c];
  return cell_value(r0, s);
}

double RadialReference::velocity(double r0) const {
  const double dr = opt_.radius / opt_.cells;
  const std::size_t N = m_.size();
  if (r0 >= r_init_[N]) return v_[N];
  const auto i = static_cast<std::size_t>(std::floor(r0 / dr));
  const double w = (r0 - r_init_[i]) / dr;
  return (1 - w) * v_[i] + w * v_[i + 1];
}

double RadialReference::kinetic() const {
  double k = 0;
  for (std::size_t i = 1; i < v_.size(); ++i) k += 0.5 * node_mass_[i] * v_[i] * v_[i];
  return k;
}

double RadialReference::work() const {
  double w = 0;
  for (std::size_t c = 0; c < m_.size(); ++c) w += m_[c] * e_[c];
  return w;
}

double RadialReference::max_plastic_strain() const {
  return *std::max_element(eps_p_.begin(), eps_p_.end());
}

}  // namespace shard::testing
