#pragma once
// The case-file spelling of each enumerated option (interface.md "Case file"), for writing
// the case as run and for `shard check`. The parser accepts exactly these names.
#include "shard/scene/case.hpp"

namespace shard {

inline const char* geometry_name(Geometry g) {
  return g == Geometry::axisymmetric ? "axisymmetric" : "planar";
}
inline const char* kernel_name(KernelKind k) {
  return k == KernelKind::cubic_spline ? "cubic_spline" : "wendland_c2";
}
inline const char* reconstruction_name(Reconstruction r) {
  return r == Reconstruction::first_order ? "first_order" : "muscl";
}
inline const char* limiter_name(Limiter l) { return l == Limiter::van_leer ? "van_leer" : "minmod"; }
inline const char* deviator_rate_name(DeviatorRate d) {
  return d == DeviatorRate::contact ? "contact" : "gradient";
}
inline const char* jh2_update_name(Jh2Update u) {
  return u == Jh2Update::iterative ? "iterative" : "explicit";
}

}  // namespace shard
