#pragma once
// Helpers shared by the output-layer tests: scratch directories and a hand-filled store.
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "shard/particles/particle_store.hpp"

namespace shard::test {

/// A fresh empty directory under the system temp dir, removed on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("shard_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& s) const { return path_ / s; }

 private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> v;
  std::string line;
  while (std::getline(in, line)) v.push_back(line);
  return v;
}

/// n owned particles with distinct, recognisable values in every array (i-dependent), plus
/// one halo row that writers must skip.
inline ParticleStore hand_filled_store(std::size_t n, bool deviator, bool damage) {
  ParticleStore s;
  s.has_deviator = deviator;
  s.has_plastic = damage;
  s.has_damage = damage;
  s.has_temperature = damage;  // with `damage`, every registry field is carried
  s.has_nonlocal = damage;
  s.resize_owned(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double k = static_cast<double>(i);
    s.x[i] = 1e-3 * k;
    s.y[i] = 2e-3 + 1e-4 * k;
    s.vx[i] = 100 + k;
    s.vy[i] = -5 - k;
    s.mass[i] = 1e-6 * (1 + k);
    s.rho[i] = 2500 + k;
    s.e[i] = 1e3 * k;
    s.P[i] = 1e9 * (1 + k);
    s.cL[i] = 9000 + k;
    s.cS[i] = 6000 + k;
    if (deviator) {
      s.sxx[i] = 1e8 * (1 + k);
      s.syy[i] = -2e8 * (1 + k);
      s.szz[i] = 1e8 * (1 + k);
      s.sxy[i] = 3e7 * (1 + k);
    }
    if (damage) {
      s.D[i] = 0.1 * k;
      s.dP[i] = 1e6 * k;
      s.eps_p[i] = 1e-3 * k;
      s.sig_e[i] = 5e8 + k;
      s.sig_e_prev[i] = 4e8 + k;
      s.temperature[i] = 294 + k;
      s.damage_driver[i] = 2e3 * k;
    }
    s.body[i] = static_cast<std::int32_t>(i % 2);
    s.id[i] = static_cast<std::int32_t>(100 + i);
  }
  if (n > 0) s.add_halo(ParticleStore(s), 0);
  return s;
}

}  // namespace shard::test
