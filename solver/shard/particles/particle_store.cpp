#include "shard/particles/particle_store.hpp"

#include <algorithm>
#include <iterator>

#include "shard/particles/field_registry.hpp"

namespace shard {

namespace {
// f(array) for every identity and bookkeeping int array.
template <class F>
void for_each_identity_array(ParticleStore& s, F&& f) {
  for (const IdentityField& d : kIdentityFields) f(s.*(d.member));
}
}  // namespace

void ParticleStore::resize_owned(std::size_t n) {
  n_owned = n;
  for_each_carried_field(*this, [n](const StoreField&, std::vector<double>& v) { v.assign(n, 0.0); });
  for_each_identity_array(*this, [n](std::vector<std::int32_t>& v) { v.assign(n, 0); });
}

void ParticleStore::clear_halo() {
  const std::size_t n = n_owned;
  for_each_carried_field(*this, [n](const StoreField&, std::vector<double>& v) { v.resize(n); });
  for_each_identity_array(*this, [n](std::vector<std::int32_t>& v) { v.resize(n); });
}

std::size_t ParticleStore::add_halo(const ParticleStore& from, std::size_t k) {
  const std::size_t row = size();
  for (const StoreField& d : kStoreFields)
    if (carries(d.carrier)) {
      const std::vector<double>& src = from.*(d.member);
      (this->*(d.member)).push_back(k < src.size() ? src[k] : 0.0);
    }
  for (const IdentityField& d : kIdentityFields) (this->*(d.member)).push_back((from.*(d.member))[k]);
  return row;
}

void ParticleStore::copy_owned_from(const ParticleStore& src) {
  carry_like(src);
  n_owned = src.n_owned;
  const auto n = static_cast<std::ptrdiff_t>(src.n_owned);
  // Sized first, then each thread copies its static share of the rows of every field (the
  // step's copy of the committed state: ~20 fields of n doubles). The rows, not the fields,
  // are split so that each thread copies what it wrote in the step's passes: split by field,
  // half of the copy reads cache lines last written by the other core.
  for (const StoreField& d : kStoreFields) {
    std::vector<double>& dst = this->*(d.member);
    if (!carries(d.carrier))
      dst.clear();
    else
      dst.resize(src.n_owned);
  }
#pragma omp parallel
  for (const StoreField& d : kStoreFields) {
    if (!carries(d.carrier)) continue;
    const double* from = (src.*(d.member)).data();
    double* to = (this->*(d.member)).data();
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t k = 0; k < n; ++k) to[k] = from[k];
  }
  for (const IdentityField& d : kIdentityFields) {
    const std::vector<std::int32_t>& from = src.*(d.member);
    (this->*(d.member)).assign(from.begin(), from.begin() + n);
  }
}

std::size_t ParticleStore::bytes() const {
  std::size_t b = 0;
  for (const StoreField& d : kStoreFields) b += (this->*(d.member)).capacity() * sizeof(double);
  for (const IdentityField& d : kIdentityFields) b += (this->*(d.member)).capacity() * sizeof(std::int32_t);
  return b;
}

}  // namespace shard
