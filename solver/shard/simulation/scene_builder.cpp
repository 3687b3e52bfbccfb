#include "shard/simulation/scene_builder.hpp"

#include <limits>

#include "shard/particles/lattice.hpp"

namespace shard {

std::vector<Material> build_materials(const Case& c) {
  std::vector<Material> out;
  out.reserve(c.bodies.size());
  for (const BodySpec& b : c.bodies) out.emplace_back(c.material(b.material));
  return out;
}

void build_particles(const Case& c, const std::vector<Material>& materials, ParticleStore& s,
                     std::vector<BodyInfo>& bodies) {
  const double dx = c.scene.spacing;
  s.has_deviator = false;
  s.has_plastic = false;
  s.has_damage = false;
  s.has_temperature = false;
  s.has_nonlocal = false;
  for (const Material& m : materials) {
    s.has_deviator = s.has_deviator || m.has_deviator();
    s.has_plastic = s.has_plastic || m.has_return_mapping();
    s.has_damage = s.has_damage || m.has_damage();
    s.has_temperature = s.has_temperature || m.has_temperature();
    s.has_nonlocal = s.has_nonlocal || m.damage_length() > 0.0;
  }
  std::vector<std::vector<LatticePoint>> pts;
  std::size_t total = 0;
  for (const BodySpec& b : c.bodies) {
    pts.push_back(fill_shape(body_shape(b), dx, c.scene.geometry));
    total += pts.back().size();
  }
  s.resize_owned(total);
  bodies.clear();
  std::size_t k = 0;
  for (std::size_t bi = 0; bi < c.bodies.size(); ++bi) {
    const BodySpec& b = c.bodies[bi];
    const Material& m = materials[bi];
    BodyInfo info;
    info.name = b.name;
    info.material = m.name();
    info.first = k;
    info.count = pts[bi].size();
    info.eos = m.params().eos;
    info.strength = m.params().strength;
    bodies.push_back(info);
    const PointState st = m.initial_state(m.rho0(), 0.0);
    for (const LatticePoint& p : pts[bi]) {
      s.x[k] = p.x;
      s.y[k] = p.y;
      s.vx[k] = b.velocity.x();
      s.vy[k] = b.velocity.y();
      s.rho[k] = st.rho;
      s.e[k] = st.e;
      s.P[k] = st.P;
      if (s.has_temperature) s.temperature[k] = st.temperature;
      s.mass[k] = lattice_mass(c.scene.geometry, st.rho, p.y, dx);
      s.cL[k] = m.longitudinal_speed(st.rho, st.e);
      s.cS[k] = m.shear_speed(st.rho);
      s.body[k] = static_cast<std::int32_t>(bi);
      s.id[k] = static_cast<std::int32_t>(k);
      ++k;
    }
  }
}

std::vector<ProbeGauge> build_probes(const Case& c, const ParticleStore& s,
                                     const std::vector<BodyInfo>& bodies) {
  std::vector<ProbeGauge> out;
  for (const ProbeSpec& p : c.probes) {
    ProbeGauge g;
    g.name = p.name;
    int body = -1;
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].name == p.body) body = static_cast<int>(b);
    double best = std::numeric_limits<double>::infinity();
    std::int32_t nearest = -1;
    for (std::size_t k = 0; k < s.n_owned; ++k) {
      if (body >= 0 && s.body[k] != body) continue;
      const double d = (Vec2(s.x[k], s.y[k]) - p.at).norm();
      if (p.radius > 0.0 && d <= p.radius) g.ids.push_back(s.id[k]);
      if (d < best) {
        best = d;
        nearest = s.id[k];
      }
    }
    if (g.ids.empty() && nearest >= 0) g.ids.push_back(nearest);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace shard
