#pragma once
// Full neighbour lists of the owned particles (method.md §2), in the order that makes every
// per-particle sum canonical: each particle's neighbours are sorted by their key (global id
// and image code, interaction/pair_inputs.hpp), so a sum over neighbours visits them in the
// same order whatever the thread count, the SIMD width, the rank decomposition or the step
// at which the list was built. Pairs outside the kernel support contribute nothing, so a
// list built with a skin (cutoff = support + skin) gives the same sums as an exact one.
//
// Layout: ELL blocks of kBlock consecutive owned particles (one SIMD lane each). Block b has
// slots[b] slots; slot s of lane l holds the s-th neighbour of particle kBlock·b + l, or the
// sentinel row (far away, so outside every support) past that particle's count.
#include <cstddef>

#include "shard/core/headroom.hpp"
#include <cstdint>
#include <vector>

namespace shard {

struct NeighbourList {
  static constexpr int kBlock = 8;

  std::size_t n_owned = 0;
  double cutoff = 0;                    // pairs closer than this at build time are listed
  std::int32_t sentinel = 0;            // the row padding slots point at
  std::vector<std::int32_t> count;      // neighbours per owned particle
  std::vector<double> lower;            // neighbours with a smaller key (they come first)
  std::vector<std::int32_t> slots;      // per block: the largest count of its particles
  std::vector<std::size_t> offset;      // per block: start of its slots in `index`
  std::vector<std::int32_t> index;      // ELL: index[offset[b] + s·kBlock + lane]

  std::size_t blocks() const { return slots.size(); }
  /// Row of the s-th neighbour of owned particle i (s < count[i]).
  std::int32_t neighbour(std::size_t i, int s) const {
    return index[offset[i / kBlock] + static_cast<std::size_t>(s) * kBlock + i % kBlock];
  }
  std::size_t entries() const;  // listed pairs, Σ count
  std::size_t bytes() const;
};

/// The entries of a neighbour list within the kernel support at one stage, in the same order
/// and block layout, each lane's entries moved to the front of its slots: written by the
/// gradient pass, read by the pair pass, so the skin and the padding cost nothing there.
/// An entry is the list slot it came from (one byte, not the 4-byte row: ~130 B per particle
/// less at h = 1.5 Δ), kNone past each lane's count. A list with more than kMaxSlots slots in
/// a block (a local compression of ~7×) is not compacted (`usable` false): the pair pass then
/// reads the full list, which gives the same sums bit for bit (out-of-support entries add
/// nothing and the in-support ones come in the same order).
struct ActiveNeighbours {
  static constexpr std::uint8_t kNone = 255;
  static constexpr std::int32_t kMaxSlots = 255;  // slot numbers 0 … 254
  bool usable = false;
  std::vector<std::uint8_t> slot;   // list slot of each active entry; kNone past a lane's count
  std::vector<std::int32_t> slots;  // per block: the largest active count of its lanes
  /// Size for `list` (a rebuild): every entry kNone.
  void reset(const NeighbourList& list) {
    usable = true;
    for (const std::int32_t m : list.slots) usable = usable && m <= kMaxSlots;
    assign_with_headroom(slot, usable ? list.index.size() : 0, kNone);
    slots.assign(list.slots.size(), 0);
  }
  std::size_t bytes() const { return slot.capacity() + slots.capacity() * sizeof(std::int32_t); }
};

/// What a pass iterates: a list's blocks, or its active entries (`active` not null: the row
/// of lane l at active slot s is index[offset + active[offset + s·kBlock + l]·kBlock + l]).
struct NeighbourView {
  const std::int32_t* index;
  const std::int32_t* slots;
  const std::size_t* offset;
  std::size_t blocks;
  const std::uint8_t* active = nullptr;
  std::int32_t sentinel = 0;
};
inline NeighbourView view(const NeighbourList& l) {
  return {l.index.data(), l.slots.data(), l.offset.data(), l.blocks(), nullptr, l.sentinel};
}
inline NeighbourView view(const NeighbourList& l, const ActiveNeighbours& a) {
  if (!a.usable) return view(l);
  return {l.index.data(), a.slots.data(), l.offset.data(), l.blocks(), a.slot.data(), l.sentinel};
}

/// Scratch of the build, kept between builds so a rebuild allocates nothing.
struct NeighbourWorkspace {
  std::vector<std::int32_t> cell_of, start, members, fill;
  std::vector<double> mx, my;  // the members' positions in cell order (contiguous per column)
};

/// Build the lists of owned rows [0, n_owned) against all rows [0, n_rows) closer than
/// `cutoff` (excluding the row itself). `x`, `y` are the rows' positions, `key` their sort
/// keys; padding slots get `sentinel`. Deterministic; parallel over blocks.
void build_neighbour_list(const double* x, const double* y, const std::int64_t* key,
                          std::size_t n_owned, std::size_t n_rows, double cutoff,
                          std::int32_t sentinel, NeighbourList& out, NeighbourWorkspace& work);

}  // namespace shard
