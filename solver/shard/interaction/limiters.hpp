#pragma once
// Slope limiters for the MUSCL reconstruction (method.md §3 "Higher order").
// Arguments: a = the particle's gradient increment along the pair, b = the pair difference.
// Branch-free on any number type (double or a SIMD pack, simd/pack.hpp).
#include "shard/simd/pack.hpp"

namespace shard {

struct Minmod {
  // The smaller of the two in magnitude where they agree in sign (then it carries their
  // common sign), else 0.
  template <class R>
  SHARD_INLINE static R limit(R a, R b) {
    using simd::min_abs, simd::select;
    return select(a * b > R(0.0), min_abs(a, b), R(0.0));
  }
};

struct VanLeer {
  template <class R>
  SHARD_INLINE static R limit(R a, R b) {
    using simd::select;
    const R ab = a * b;
    const R s = a + b;
    const R v = R(2.0) * ab / select(s != R(0.0), s, R(1.0));
    return select(ab > R(0.0), v, R(0.0));
  }
};

}  // namespace shard
