#include "shard/simulation/stage.hpp"

#include <algorithm>

#include "shard/core/headroom.hpp"

namespace shard {

RateStage::RateStage(const InteractionOptions& opt, const Kernel& kernel, Geometry g,
                     const std::vector<WallSpec>& walls, PassWidth width)
    : driver_(opt, kernel, width), images_(g, walls) {
  inputs_.body_slots = opt.body_slots;
}

void RateStage::pack(const ParticleStore& s, double time) {
  const std::size_t n_local = s.size();
  inputs_.resize(s.n_owned, n_local, n_local + images_.count());
  pack_local_rows(s, driver_.options().geometry, images_.key_stride(), inputs_);
  images_.fill(inputs_, time);
}

void RateStage::rebuild(const ParticleStore& s, double time, double cutoff) {
  // Images of the local rows within the cutoff of a plane (they hold until the next rebuild).
  // Sized for the previous image count, so an unchanged choice resizes nothing.
  const std::size_t n_local = s.size();
  inputs_.resize(s.n_owned, n_local, n_local + images_.count());
  pack_local_rows(s, driver_.options().geometry, images_.key_stride(), inputs_);
  images_.select(inputs_, time, cutoff);
  pack(s, time);
  inputs_.sliding_rows = has_sliding_rows(inputs_);
  const std::size_t n = inputs_.n_rows;
  resize_with_headroom(xs_, n);
  resize_with_headroom(ys_, n);
  resize_with_headroom(keys_, n);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    xs_[k] = inputs_.x(k);
    ys_[k] = inputs_.y(k);
    keys_[k] = static_cast<std::int64_t>(inputs_.rows[k].key);
  }
  build_neighbour_list(xs_.data(), ys_.data(), keys_.data(), s.n_owned, n, cutoff,
                       inputs_.sentinel(), list_, work_);
  active_.reset(list_);
}

NeighbourStats RateStage::stats() const {
  NeighbourStats st;
  const double n = static_cast<double>(std::max<std::size_t>(list_.n_owned, 1));
  double listed = 0, active = 0;
  for (std::size_t b = 0; b < list_.blocks(); ++b) {
    listed += list_.slots[b] * NeighbourList::kBlock;
    if (b < active_.slots.size()) active += active_.slots[b] * NeighbourList::kBlock;
  }
  std::size_t pairs = 0;
  for (const std::uint8_t a : active_.slot) pairs += a != ActiveNeighbours::kNone;
  st.listed_per_particle = listed / n;
  st.active_per_particle = active / n;
  st.pairs_per_particle = static_cast<double>(pairs) / n;
  return st;
}

void RateStage::evaluate(const ParticleStore& s, double time, Rates& out, const HaloGradients& halo,
                         StepProfile* profile) {
  StepProfile unused;
  StepProfile& p = profile ? *profile : unused;
  PhaseClock clock;
  pack(s, time);
  if (driver_.options().artificial_stress > 0.0)
    pack_artificial_stress(driver_.options().artificial_stress, inputs_);
  clock.lap(p.pack);
  if (driver_.needs_gradients(s.has_deviator)) {
    driver_.gradients(inputs_, list_, active_);
    if (halo) halo(inputs_);
    images_.fill_gradients(inputs_);
    if (driver_.partner_gradients(inputs_, list_)) {  // the rows at contacts, again
      if (halo) halo(inputs_);
      images_.fill_gradients(inputs_);
    }
    clock.lap(p.gradients);
    driver_.rates(s, inputs_, view(list_, active_), out);  // the pairs within the support
  } else {
    driver_.rates(s, inputs_, view(list_), out);
  }
  clock.lap(p.pairs);
}

}  // namespace shard
