// Halo copies (halo.hpp).
#include "shard/parallel/halo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "shard/parallel/migration.hpp"
#include "shard/particles/field_registry.hpp"

namespace shard::parallel {

namespace {

struct Box {
  double x0, y0, x1, y1;
};

double distance(const Box& b, double x, double y) {
  const double dx = std::fmax(std::fmax(b.x0 - x, x - b.x1), 0.0);
  const double dy = std::fmax(std::fmax(b.y0 - y, y - b.y1), 0.0);
  return std::hypot(dx, dy);
}

}  // namespace

void Halo::build(const Communicator& comm, ParticleStore& s, double range) {
  const auto P = static_cast<std::size_t>(comm.size());
  s.clear_halo();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Box mine{kInf, kInf, -kInf, -kInf};
  for (std::size_t k = 0; k < s.n_owned; ++k) {
    mine.x0 = std::fmin(mine.x0, s.x[k]);
    mine.y0 = std::fmin(mine.y0, s.y[k]);
    mine.x1 = std::fmax(mine.x1, s.x[k]);
    mine.y1 = std::fmax(mine.y1, s.y[k]);
  }
  const std::vector<Box> boxes = comm.all_gather(std::vector<Box>{mine});
  send_.assign(P, {});
  std::vector<std::vector<double>> to(P);
  const std::size_t L = record_doubles(s);
  for (std::size_t r = 0; r < P; ++r) {
    if (r == static_cast<std::size_t>(comm.rank()) || !(boxes[r].x0 <= boxes[r].x1)) continue;
    // Only ranks whose box comes within range of mine can need any of my particles.
    if (!(std::fmax(std::fmax(boxes[r].x0 - mine.x1, mine.x0 - boxes[r].x1), 0.0) < range &&
          std::fmax(std::fmax(boxes[r].y0 - mine.y1, mine.y0 - boxes[r].y1), 0.0) < range))
      continue;
    for (std::size_t k = 0; k < s.n_owned; ++k)
      if (distance(boxes[r], s.x[k], s.y[k]) < range) {
        send_[r].push_back(k);
        pack_record(s, k, to[r]);
      }
  }
  const std::vector<std::vector<double>> got = comm.exchange(to, nullptr, &build_);
  recv_.assign(P, 0);
  for (std::size_t r = 0; r < P; ++r) {
    append_records(s, got[r]);
    recv_[r] = got[r].size() / std::max<std::size_t>(L, 1);
  }
  rows_ = s.n_halo();
}

std::size_t Halo::sent_rows() const {
  std::size_t n = 0;
  for (const auto& v : send_) n += v.size();
  return n;
}

void Halo::refresh_state(const Communicator& comm, ParticleStore& s) {
  const auto P = static_cast<std::size_t>(comm.size());
  std::vector<const StoreField*> fields;
  for (const StoreField& f : kStoreFields)
    if (f.halo && s.carries(f.carrier)) fields.push_back(&f);
  const std::size_t L = fields.size();
  std::vector<std::vector<double>> to(P);
  for (std::size_t r = 0; r < P; ++r) {
    to[r].reserve(send_[r].size() * L);
    for (std::size_t k : send_[r])
      for (const StoreField* f : fields) to[r].push_back((s.*(f->member))[k]);
  }
  std::vector<std::size_t> known(P);
  for (std::size_t r = 0; r < P; ++r) known[r] = recv_[r] * L;
  const std::vector<std::vector<double>> got = comm.exchange(to, &known, &state_);
  std::size_t row = s.n_owned;
  for (std::size_t r = 0; r < P; ++r)
    for (std::size_t q = 0; q < recv_[r]; ++q, ++row)
      for (std::size_t f = 0; f < L; ++f) (s.*(fields[f]->member))[row] = got[r][q * L + f];
}

void Halo::refresh_gradients(const Communicator& comm, PairInputs& t) {
  // Per row: the corrected gradients with the foreign colour gradient (PairRow::g), then the
  // plane-slot colour gradient (PairInputs::plane_colour) and the per-body colour slots
  // (PairInputs::body_colour), which images of halo rows map.
  const auto P = static_cast<std::size_t>(comm.size());
  constexpr std::size_t G = PairInputs::kGrads;
  const std::size_t S = t.body_slots ? PairInputs::kSlotDoubles : 0, L = G + 2 + S;
  std::vector<std::vector<double>> to(P);
  for (std::size_t r = 0; r < P; ++r) {
    to[r].reserve(send_[r].size() * L);
    for (std::size_t k : send_[r]) {
      to[r].insert(to[r].end(), t.rows[k].g, t.rows[k].g + G);
      to[r].push_back(t.plane_colour[2 * k]);
      to[r].push_back(t.plane_colour[2 * k + 1]);
      if (S) to[r].insert(to[r].end(), &t.body_colour[S * k], &t.body_colour[S * k] + S);
    }
  }
  std::vector<std::size_t> known(P);
  for (std::size_t r = 0; r < P; ++r) known[r] = recv_[r] * L;
  const std::vector<std::vector<double>> got = comm.exchange(to, &known, &gradients_);
  std::size_t row = t.n_owned;
  for (std::size_t r = 0; r < P; ++r)
    for (std::size_t q = 0; q < recv_[r]; ++q, ++row) {
      const double* in = &got[r][q * L];
      std::copy_n(in, G, t.rows[row].g);
      t.plane_colour[2 * row] = in[G];
      t.plane_colour[2 * row + 1] = in[G + 1];
      if (S) std::copy_n(in + G + 2, S, &t.body_colour[S * row]);
    }
}

}  // namespace shard::parallel
