#pragma once
// The ranks of a run as an object (architecture.md "Ranks"): every collective the solver uses
// goes through this small interface, so a serial run is the same code with a one-rank
// communicator that never calls MPI (and works without mpirun, without MPI_Init).
//
// Data are moved as bytes of trivially copyable values; the order of a gather is the rank
// order, so a root that sorts what it gathered by a particle key gets an order that does not
// depend on the rank count.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace shard::parallel {

/// Time and volume of the messages of one kind (halo refresh, migration, reductions).
struct TrafficCounter {
  double seconds = 0;      // wall time inside the exchange calls (waiting included)
  std::size_t bytes = 0;   // bytes sent by this rank
  std::size_t calls = 0;
};

class Communicator {
 public:
  /// One rank; no MPI call is ever made.
  Communicator() = default;
  /// MPI_COMM_WORLD when MPI is initialised (shard run under mpirun), else one rank.
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool serial() const { return size_ == 1; }
  bool is_root() const { return rank_ == 0; }
  /// The MPI communicator, for libraries that take one (parallel HDF5); MPI_COMM_NULL on
  /// one rank.
  MPI_Comm handle() const { return comm_; }

  // Reductions over every rank (exact: min, max and integer sums do not depend on the order).
  double min(double v) const;
  double max(double v) const;
  std::int64_t min(std::int64_t v) const;
  std::int64_t sum(std::int64_t v) const;
  bool any(bool v) const;
  /// Element-wise over a vector (the same length on every rank).
  void min_in_place(std::vector<double>& v) const;
  void max_in_place(std::vector<double>& v) const;
  void sum_in_place(std::vector<std::int64_t>& v) const;

  /// Every rank's vector concatenated in rank order, on `root` only (others get nothing).
  template <class T>
  std::vector<T> gather(const std::vector<T>& mine, int root = 0) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> out;
    std::vector<char> bytes = gather_bytes(as_bytes(mine), root, false);
    from_bytes(bytes, out);
    return out;
  }
  /// Every rank's vector concatenated in rank order, on every rank.
  template <class T>
  std::vector<T> all_gather(const std::vector<T>& mine) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<T> out;
    std::vector<char> bytes = gather_bytes(as_bytes(mine), 0, true);
    from_bytes(bytes, out);
    return out;
  }
  /// Personalised exchange: to[r] goes to rank r; returns what each rank sent here.
  /// `known` (optional): the sizes this rank receives, when both sides know them already.
  template <class T>
  std::vector<std::vector<T>> exchange(const std::vector<std::vector<T>>& to,
                                       const std::vector<std::size_t>* known = nullptr,
                                       TrafficCounter* traffic = nullptr) const {
    static_assert(std::is_trivially_copyable_v<T>);
    std::vector<std::vector<char>> send(to.size());
    for (std::size_t r = 0; r < to.size(); ++r) send[r] = as_bytes(to[r]);
    std::vector<std::size_t> known_bytes;
    if (known)
      for (std::size_t n : *known) known_bytes.push_back(n * sizeof(T));
    std::vector<std::vector<char>> got = exchange_bytes(send, known ? &known_bytes : nullptr, traffic);
    std::vector<std::vector<T>> out(got.size());
    for (std::size_t r = 0; r < got.size(); ++r) from_bytes(got[r], out[r]);
    return out;
  }
  /// A trivially copyable value of rank `root` on every rank.
  template <class T>
  T broadcast_value(const T& v, int root) const {
    static_assert(std::is_trivially_copyable_v<T>);
    if (serial()) return v;
    std::string b(reinterpret_cast<const char*>(&v), sizeof(T));
    b = broadcast(b, root);
    T out;
    std::memcpy(static_cast<void*>(&out), b.data(), sizeof(T));
    return out;
  }
  /// `text` of rank `root` on every rank.
  std::string broadcast(const std::string& text, int root) const;
  void barrier() const;

 private:
  template <class T>
  static std::vector<char> as_bytes(const std::vector<T>& v) {
    const char* p = reinterpret_cast<const char*>(v.data());
    return std::vector<char>(p, p + v.size() * sizeof(T));
  }
  template <class T>
  static void from_bytes(const std::vector<char>& b, std::vector<T>& out) {
    out.resize(b.size() / sizeof(T));
    if (!b.empty()) std::memcpy(static_cast<void*>(out.data()), b.data(), out.size() * sizeof(T));
  }
  std::vector<char> gather_bytes(const std::vector<char>& mine, int root, bool all) const;
  std::vector<std::vector<char>> exchange_bytes(const std::vector<std::vector<char>>& send,
                                                const std::vector<std::size_t>* known,
                                                TrafficCounter* traffic) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, size_ = 1;
};

}  // namespace shard::parallel
