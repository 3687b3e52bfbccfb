#pragma once
// The axisymmetric glass-rod pair at 500 m/s (the paper's scene, coarse: Δ = 0.25 mm, 1 µs)
// that the decomposed-run tests share: an impactor from x0 to the contact plane xc of radius
// r_impactor onto a target from xc to 10 mm of radius 2.5 mm (mm). The defaults are the
// paper's geometry shortened to 10 mm rods.
#include <sstream>
#include <string>

namespace shard::test {

inline std::string glass_rods_text(double x0 = -10, double xc = 0, double r_impactor = 2.5) {
  std::ostringstream t;
  t << "[scene]\ngeometry = \"axisymmetric\"\nspacing  = \"0.25 mm\"\nend_time = \"1 us\"\n"
    << "[[body]]\nname = \"impactor\"\nmaterial = \"soda-lime-glass\"\n"
    << "x = [\"" << x0 << " mm\", \"" << xc << " mm\"]\ny = [\"0 mm\", \"" << r_impactor << " mm\"]\n"
    << "velocity = [\"500 m/s\", \"0 m/s\"]\n"
    << "[[body]]\nname = \"target\"\nmaterial = \"soda-lime-glass\"\n"
    << "x = [\"" << xc << " mm\", \"10 mm\"]\ny = [\"0 mm\", \"2.5 mm\"]\n";
  return t.str();
}

}  // namespace shard::test
