#include "shard/output/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "shard/output/atomic_file.hpp"

namespace shard::output {

namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string sums_json(const GlobalSums& g, const std::string& indent) {
  const std::string i2 = indent + "  ";
  std::string s = "{\n";
  s += i2 + "\"mass\": " + num(g.mass) + ",\n";
  s += i2 + "\"px\": " + num(g.px) + ",\n";
  s += i2 + "\"py\": " + num(g.py) + ",\n";
  s += i2 + "\"kinetic\": " + num(g.kinetic) + ",\n";
  s += i2 + "\"internal\": " + num(g.internal) + ",\n";
  s += i2 + "\"total\": " + num(g.total) + ",\n";
  s += i2 + "\"max_D\": " + num(g.max_D) + ",\n";
  s += i2 + "\"failed_fraction\": " + num(g.failed_fraction) + "\n";
  s += indent + "}";
  return s;
}

}  // namespace

std::string json_quote(const std::string& s) {
  std::string o = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += static_cast<char>(c);
        }
    }
  }
  return o + "\"";
}

ConservationScope conservation_scope(const Case& c) {
  ConservationScope s;
  std::string on_x, on_y, moving;  // the walls that take up momentum along x / y, that move
  auto add = [](std::string& list, std::size_t k) { list += (list.empty() ? "wall[" : ", wall[") + std::to_string(k) + "]"; };
  for (std::size_t k = 0; k < c.walls.size(); ++k) {
    const WallSpec& w = c.walls[k];
    // A free-slip wall pushes along its normal only; a no-slip one along the wall as well.
    if (!w.slip || w.normal.x() != 0) add(on_x, k);
    if (!w.slip || w.normal.y() != 0) add(on_y, k);
    if (w.velocity.norm() > 0) add(moving, k);
  }
  std::vector<std::string> why;
  if (c.scene.geometry == Geometry::axisymmetric) why.push_back("py (radial) is not conserved in an axisymmetric scene");
  if (!on_x.empty()) why.push_back(on_x + " take" + (on_x.find(',') == std::string::npos ? "s" : "") + " up momentum along x");
  if (!on_y.empty()) why.push_back(on_y + " take" + (on_y.find(',') == std::string::npos ? "s" : "") + " up momentum along y");
  s.px = on_x.empty();
  s.py = on_y.empty() && c.scene.geometry != Geometry::axisymmetric;
  if (!why.empty()) {
    for (std::size_t k = 0; k < why.size(); ++k) s.momentum_note += (k ? "; " : "") + why[k];
    s.momentum_note += s.px || s.py ? std::string(": momentum error over ") + (s.px ? "px" : "py") + " only"
                                    : ": no momentum component is conserved";
  }
  if (!moving.empty()) {
    s.energy = false;
    s.energy_note = moving + (moving.find(',') == std::string::npos ? " moves and does" : " move and do") + " work on the bodies";
  }
  return s;
}

ConservationErrors conservation_errors(const GlobalSums& a, const GlobalSums& b, const ConservationScope& s) {
  auto rel = [](double change, double ref) { return std::abs(change) / (ref > 0 ? ref : 1.0); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ConservationErrors e;
  e.mass = rel(b.mass - a.mass, std::abs(a.mass));
  const double ax = s.px ? a.px : 0, ay = s.py ? a.py : 0;
  const double p0 = std::hypot(ax, ay);
  const double pref = std::max(p0, std::sqrt(2.0 * std::abs(a.mass) * std::abs(a.total)));
  e.momentum = s.px || s.py ? rel(std::hypot(s.px ? b.px - a.px : 0, s.py ? b.py - a.py : 0), pref) : nan;
  e.energy = s.energy ? rel(b.total - a.total, std::abs(a.total)) : nan;
  return e;
}

std::string summary_json(const RunSummary& r) {
  const ConservationErrors ce = conservation_errors(r.initial, r.final_, r.scope);
  const bool rz = r.geometry == Geometry::axisymmetric;
  const double pps = r.wall_seconds > 0
                         ? static_cast<double>(r.particles) * static_cast<double>(r.steps) / r.wall_seconds
                         : 0.0;
  std::string s = "{\n";
  s += "  \"status\": " + json_quote(r.status) + ",\n";
  s += "  \"version\": " + json_quote(r.version) + ",\n";
  s += "  \"title\": " + json_quote(r.title) + ",\n";
  s += "  \"case\": " + json_quote(r.case_path) + ",\n";
  s += "  \"particles\": " + std::to_string(r.particles) + ",\n";
  s += "  \"threads\": " + std::to_string(r.threads) + ",\n";
  s += "  \"ranks\": " + std::to_string(r.ranks) + ",\n";
  s += "  \"steps\": " + std::to_string(r.steps) + ",\n";
  s += "  \"final_step\": " + std::to_string(r.final_step) + ",\n";
  s += "  \"final_time\": " + num(r.final_time) + ",\n";
  s += "  \"end_time\": " + num(r.end_time) + ",\n";
  s += "  \"wall_seconds\": " + num(r.wall_seconds) + ",\n";
  s += "  \"particle_steps_per_second\": " + num(pps) + ",\n";
  s += "  \"frames\": " + std::to_string(r.frames) + ",\n";
  s += "  \"contact_impulses\": " + std::to_string(r.contact_impulses) + ",\n";
  s += "  \"conservation_errors\": {\n";
  s += "    \"mass\": " + num(ce.mass) + ",\n";
  s += "    \"momentum\": " + num(ce.momentum) + ",\n";
  s += "    \"energy\": " + num(ce.energy) + "\n";
  s += "  },\n";
  s += "  \"conservation_notes\": {";
  std::string notes;
  if (!r.scope.momentum_note.empty()) notes += "\n    \"momentum\": " + json_quote(r.scope.momentum_note);
  if (!r.scope.energy_note.empty()) notes += std::string(notes.empty() ? "" : ",") + "\n    \"energy\": " + json_quote(r.scope.energy_note);
  s += notes + (notes.empty() ? "},\n" : "\n  },\n");
  // The units of every dimensional number here (sums per metre of depth in planar runs).
  s += "  \"units\": {\n";
  s += "    \"time\": \"s\",\n";
  s += "    \"wall_seconds\": \"s\",\n";
  s += "    \"particle_steps_per_second\": \"1/s\",\n";
  s += std::string("    \"mass\": \"") + (rz ? "kg" : "kg/m") + "\",\n";
  s += std::string("    \"momentum\": \"") + (rz ? "kg*m/s" : "kg*m/s/m") + "\",\n";
  s += std::string("    \"energy\": \"") + (rz ? "J" : "J/m") + "\",\n";
  s += "    \"conservation_errors\": \"1\"\n";
  s += "  },\n";
  s += "  \"initial\": " + sums_json(r.initial, "  ") + ",\n";
  s += "  \"final\": " + sums_json(r.final_, "  ");
  if (!r.rank_traffic.empty()) {
    // Per rank and per step (bytes sent by the rank; seconds inside the exchanges).
    const double steps = std::max<double>(static_cast<double>(r.steps), 1.0);
    s += ",\n  \"parallel\": [";
    for (std::size_t k = 0; k < r.rank_traffic.size(); ++k) {
      const RankTraffic& t = r.rank_traffic[k];
      s += std::string(k ? "," : "") + "\n    {\"rank\": " + std::to_string(k) + ", \"owned\": " + num(t.owned) +
           ", \"halo_rows\": " + num(t.halo_rows) + ", \"halo_rows_sent\": " + num(t.halo_sent) +
           ", \"rebalances\": " + num(t.rebalances) +
           ", \"halo_bytes_per_step\": " + num(t.halo_bytes / steps) +
           ", \"halo_seconds_per_step\": " + num(t.halo_seconds / steps) +
           ", \"rebalance_bytes_per_step\": " + num(t.rebalance_bytes / steps) +
           ", \"rebalance_seconds_per_step\": " + num(t.rebalance_seconds / steps) +
           ", \"contact_seconds_per_step\": " + num(t.contact_seconds / steps) +
           ", \"cost\": " + num(t.cost) + "}";
    }
    s += "\n  ]";
  }
  if (r.failure) {
    const FailureInfo& f = *r.failure;
    s += ",\n  \"failure\": {\n";
    s += "    \"message\": " + json_quote(f.message) + ",\n";
    s += "    \"particle\": " + std::to_string(f.particle) + ",\n";
    s += "    \"body\": " + json_quote(f.body) + ",\n";
    s += "    \"field\": " + json_quote(f.field) + ",\n";
    s += "    \"value\": " + num(f.value) + ",\n";
    s += "    \"step\": " + std::to_string(f.step) + ",\n";
    s += "    \"time\": " + num(f.time) + "\n";
    s += "  }";
  }
  s += "\n}\n";
  return s;
}

void write_summary(const std::filesystem::path& path, const RunSummary& s) {
  write_file_atomically(path, summary_json(s));
}

}  // namespace shard::output
