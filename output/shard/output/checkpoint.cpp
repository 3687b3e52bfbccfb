#include "shard/output/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "shard/output/atomic_file.hpp"
#include "shard/parallel/id_blocks.hpp"
#include "shard/particles/field_registry.hpp"

namespace shard::output {

namespace fs = std::filesystem;

namespace {

constexpr int kFormatVersion = 1;

// RAII for an hid_t with its close function.
class H5 {
 public:
  H5() = default;
  H5(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~H5() { reset(); }
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  H5(H5&& o) noexcept : id_(std::exchange(o.id_, -1)), close_(o.close_) {}
  H5& operator=(H5&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, -1);
      close_ = o.close_;
    }
    return *this;
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }
  void reset() { close_now(); }
  /// Close now; the close function's status (an MPI-IO file's close is collective).
  herr_t close_now() {
    const herr_t rc = id_ >= 0 && close_ ? close_(id_) : 0;
    id_ = -1;
    return rc;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

// Silence HDF5's own error stack printing for the lifetime of the object; we report errors.
struct QuietHdf5 {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
};

const char* geometry_name(Geometry g) { return g == Geometry::planar ? "planar" : "axisymmetric"; }

// ---- writing helpers
[[noreturn]] void fail(const fs::path& p, const std::string& what) {
  throw IoError("cannot write checkpoint " + p.string() + ": " + what);
}

// One file written by one process (the default sec2 driver, whole arrays), or by every rank
// of a communicator at once (the MPI-IO driver: the same metadata calls with the same values
// on every rank, as HDF5 requires, and each rank's rows as a hyperslab of one collective
// write). Every outcome is agreed before the next call, so a failure on one rank throws on
// all of them at the same point and no rank is left waiting in a collective call.
class Writer {
 public:
  Writer(const parallel::Communicator& comm, const fs::path& target, std::size_t offset,
         std::size_t mine, std::size_t total)
      : comm_(comm), target_(target), offset_(offset), mine_(mine), total_(total) {}

  bool collective() const { return !comm_.serial(); }
  bool root() const { return comm_.is_root(); }
  std::size_t mine() const { return mine_; }
  std::size_t total() const { return total_; }
  /// Throws on every rank if `ok` is false on any.
  void check(bool ok, const std::string& what) const {
    if (collective() ? comm_.any(!ok) : !ok) fail(target_, what);
  }

  H5 create(const fs::path& file) const {
    H5 fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (collective()) {
      H5Pset_fapl_mpio(fapl.get(), comm_.handle(), MPI_INFO_NULL);
      H5Pset_coll_metadata_write(fapl.get(), true);  // metadata flushed by collective writes
    }
    H5 f(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    check(f.ok(), "cannot create " + file.string());
    return f;
  }
  /// The transfer property: collective MPI-IO on several ranks, the default on one.
  hid_t transfer() {
    if (!collective()) return H5P_DEFAULT;
    if (!dxpl_.ok()) {
      dxpl_ = H5(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
      H5Pset_dxpl_mpio(dxpl_.get(), H5FD_MPIO_COLLECTIVE);
    }
    return dxpl_.get();
  }
  /// Write this rank's rows of a 1-D dataset of total() entries; true on success.
  bool write_rows(hid_t d, hid_t mem_type, const void* data) {
    if (total_ == 0) return true;
    if (!collective()) return H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    const hsize_t n[1] = {static_cast<hsize_t>(std::max<std::size_t>(mine_, 1))};
    const hsize_t all[1] = {static_cast<hsize_t>(total_)};
    const hsize_t start[1] = {static_cast<hsize_t>(offset_)}, count[1] = {static_cast<hsize_t>(mine_)};
    H5 mem(H5Screate_simple(1, n, nullptr), H5Sclose);
    H5 file(H5Screate_simple(1, all, nullptr), H5Sclose);
    if (mine_ > 0) {
      H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    } else {  // a rank with no rows still takes part in the collective write
      H5Sselect_none(mem.get());
      H5Sselect_none(file.get());
    }
    static const double dummy = 0;
    return H5Dwrite(d, mem_type, mem.get(), file.get(), transfer(), mine_ > 0 ? data : &dummy) >= 0;
  }
  /// Write a scalar dataset: rank 0 writes, the others select nothing.
  bool write_scalar(hid_t d, hid_t mem_type, const void* data) {
    if (!collective()) return H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
    H5 mem(H5Screate(H5S_SCALAR), H5Sclose);
    H5 file(H5Screate(H5S_SCALAR), H5Sclose);
    if (!root()) {
      H5Sselect_none(mem.get());
      H5Sselect_none(file.get());
    }
    return H5Dwrite(d, mem_type, mem.get(), file.get(), transfer(), data) >= 0;
  }

 private:
  const parallel::Communicator& comm_;
  fs::path target_;
  std::size_t offset_, mine_, total_;
  H5 dxpl_;
};

void attr_string(Writer& w, hid_t obj, const char* name, const std::string& v) {
  H5 type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), v.size() + 1);  // room for the NUL of H5T_STR_NULLTERM
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5 space(H5Screate(H5S_SCALAR), H5Sclose);
  H5 a(H5Acreate2(obj, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  w.check(a.ok() && H5Awrite(a.get(), type.get(), v.c_str()) >= 0, std::string("attribute ") + name);
}

template <class T>
void attr_scalar(Writer& w, hid_t obj, const char* name, T v, hid_t type) {
  H5 space(H5Screate(H5S_SCALAR), H5Sclose);
  H5 a(H5Acreate2(obj, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  w.check(a.ok() && H5Awrite(a.get(), type, &v) >= 0, std::string("attribute ") + name);
}

template <class T>
void dataset(Writer& w, hid_t group, const char* name, const T* data, hid_t mem_type, hid_t file_type,
             const char* units, std::string_view meaning = {}) {
  const hsize_t dims[1] = {static_cast<hsize_t>(w.total())};
  H5 space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  H5 dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (dims[0] > 0 && H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) {
    const hsize_t chunk[1] = {std::min<hsize_t>(dims[0], 65536)};
    H5Pset_chunk(dcpl.get(), 1, chunk);
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 1);
  }
  H5 d(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
  w.check(d.ok(), std::string("dataset ") + name);
  w.check(w.write_rows(d.get(), mem_type, data), std::string("dataset ") + name);
  attr_string(w, d.get(), "units", units);
  // What the array is, from the field registry: in particular that sxx … szz are the
  // deviator S, where the VTU "stress" and the probe CSVs' sxx … are Cauchy stress.
  if (!meaning.empty()) attr_string(w, d.get(), "meaning", std::string(meaning));
}

// The file's content (the layout of checkpoint.hpp): `s` holds this process's rows.
void write_content(Writer& w, hid_t root, const ParticleStore& s, double time,
                   std::int64_t step, double dt, Geometry geometry, const std::string& case_toml) {
  attr_string(w, root, "format", "shard-checkpoint");
  attr_scalar(w, root, "format_version", kFormatVersion, H5T_NATIVE_INT);
  attr_string(w, root, "shard_version", SHARD_VERSION);
  attr_scalar(w, root, "time", time, H5T_NATIVE_DOUBLE);
  attr_scalar(w, root, "step", static_cast<long long>(step), H5T_NATIVE_LLONG);
  attr_scalar(w, root, "dt", dt, H5T_NATIVE_DOUBLE);
  attr_string(w, root, "geometry", geometry_name(geometry));
  attr_scalar(w, root, "n_owned", static_cast<long long>(w.total()), H5T_NATIVE_LLONG);
  attr_scalar(w, root, "has_deviator", s.has_deviator ? 1 : 0, H5T_NATIVE_INT);
  attr_scalar(w, root, "has_plastic", s.has_plastic ? 1 : 0, H5T_NATIVE_INT);
  attr_scalar(w, root, "has_damage", s.has_damage ? 1 : 0, H5T_NATIVE_INT);
  attr_scalar(w, root, "has_temperature", s.has_temperature ? 1 : 0, H5T_NATIVE_INT);
  attr_scalar(w, root, "has_nonlocal", s.has_nonlocal ? 1 : 0, H5T_NATIVE_INT);
  {
    H5 type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), case_toml.size() + 1);
    H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
    H5 space(H5Screate(H5S_SCALAR), H5Sclose);
    H5 d(H5Dcreate2(root, "case_toml", type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    w.check(d.ok() && w.write_scalar(d.get(), type.get(), case_toml.c_str()), "dataset case_toml");
  }
  H5 g(H5Gcreate2(root, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  w.check(g.ok(), "group particles");
  const std::size_t n = w.mine();
  // Every state field the store carries (field_registry.hpp), with its unit.
  for (const StoreField& f : kStoreFields) {
    if (!f.state || !s.carries(f.carrier)) continue;
    const std::vector<double>& v = s.*(f.member);
    const std::string name(f.name);
    w.check(v.size() >= n, "store array " + name + " is shorter than n_owned");
    const std::string units(f.name == "mass" ? mass_unit(geometry) : f.unit);
    dataset(w, g.get(), name.c_str(), v.data(), H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, units.c_str(), f.meaning);
  }
  for (const IdentityField& f : kIdentityFields) {
    const std::vector<std::int32_t>& v = s.*(f.member);
    const std::string name(f.name);
    w.check(v.size() >= n, "store array " + name + " is shorter than n_owned");
    dataset(w, g.get(), name.c_str(), v.data(), H5T_NATIVE_INT32, H5T_STD_I32LE, "1", f.meaning);
  }
  w.check(H5Fflush(root, H5F_SCOPE_GLOBAL) >= 0, "flush");
}

// ---- reading helpers
[[noreturn]] void bad(const fs::path& p, const std::string& what) {
  throw IoError("cannot read checkpoint " + p.string() + ": " + what);
}

bool has_attr(hid_t obj, const char* name) { return H5Aexists(obj, name) > 0; }

template <class T>
T read_attr(hid_t obj, const char* name, hid_t mem_type, const fs::path& p) {
  T v{};
  H5 a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok() || H5Aread(a.get(), mem_type, &v) < 0) bad(p, std::string("attribute ") + name);
  return v;
}

std::string read_string(hid_t a_or_d, bool is_attr, const fs::path& p, const char* what) {
  H5 ftype(is_attr ? H5Aget_type(a_or_d) : H5Dget_type(a_or_d), H5Tclose);
  if (!ftype.ok() || H5Tget_class(ftype.get()) != H5T_STRING) bad(p, std::string(what) + " is not a string");
  if (H5Tis_variable_str(ftype.get()) > 0) bad(p, std::string(what) + " is a variable-length string");
  const std::size_t size = H5Tget_size(ftype.get());
  H5 mtype(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mtype.get(), size);
  std::vector<char> buf(size + 1, '\0');
  const herr_t rc = is_attr ? H5Aread(a_or_d, mtype.get(), buf.data())
                            : H5Dread(a_or_d, mtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
  if (rc < 0) bad(p, what);
  return std::string(buf.data());
}

std::string read_attr_string(hid_t obj, const char* name, const fs::path& p) {
  H5 a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) bad(p, std::string("attribute ") + name);
  return read_string(a.get(), true, p, name);
}

template <class T>
std::vector<T> read_dataset(hid_t group, const char* name, std::size_t n, hid_t mem_type, const fs::path& p) {
  H5 d(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (!d.ok()) bad(p, std::string("missing dataset /particles/") + name);
  H5 space(H5Dget_space(d.get()), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) != 1) bad(p, std::string("dataset ") + name + " is not 1-D");
  hsize_t dims[1] = {0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  if (dims[0] != n) bad(p, std::string("dataset ") + name + " has " + std::to_string(dims[0]) + " entries, expected " + std::to_string(n));
  std::vector<T> v(n);
  if (n > 0 && H5Dread(d.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    bad(p, std::string("dataset ") + name);
  return v;
}

}  // namespace

void write_checkpoint(const fs::path& path, const ParticleStore& s, double time, std::int64_t step,
                      double dt, Geometry geometry, const std::string& case_toml) {
  QuietHdf5 quiet;
  AtomicFile out(path);
  const parallel::Communicator one;
  Writer w(one, path, 0, s.n_owned, s.n_owned);
  {
    H5 file = w.create(out.temp_path());
    write_content(w, file.get(), s, time, step, dt, geometry, case_toml);
  }
  out.commit();
}

void write_checkpoint(const fs::path& path, const parallel::Communicator& comm, const ParticleStore& s,
                      double time, std::int64_t step, double dt, Geometry geometry,
                      const std::string& case_toml) {
  QuietHdf5 quiet;
  // Rows in id order, the serial file's order: each rank first takes a consecutive block of
  // ids (parallel/id_blocks.hpp), then writes it as one hyperslab.
  parallel::IdBlock block;
  try {
    block = parallel::id_block(comm, s);
  } catch (const std::runtime_error& e) {  // thrown on every rank alike
    fail(path, e.what());
  }
  if (comm.serial()) return write_checkpoint(path, block.rows, time, step, dt, geometry, case_toml);
  Writer w(comm, path, block.offset, block.rows.n_owned, block.total);
  // One temporary name, rank 0's; rank 0 renames it over the target once every rank has
  // closed the file (nothing is replaced if any step failed).
  std::optional<AtomicFile> out;
  if (comm.is_root()) out.emplace(path);
  const fs::path temp = comm.broadcast(out ? out->temp_path().string() : std::string(), 0);
  {
    H5 file = w.create(temp);
    write_content(w, file.get(), block.rows, time, step, dt, geometry, case_toml);
    w.check(file.close_now() >= 0, "close");
  }
  comm.barrier();
  std::string error;
  if (out) try {
      out->commit();
    } catch (const IoError& e) {
      error = e.what();
    }
  const std::string agreed = comm.broadcast(error, 0);
  if (!agreed.empty()) throw IoError(agreed);
}

Checkpoint read_checkpoint(const fs::path& path) {
  QuietHdf5 quiet;
  if (H5Fis_hdf5(path.c_str()) <= 0) bad(path, "not an HDF5 file");
  H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) bad(path, "cannot open");
  const hid_t root = file.get();
  if (!has_attr(root, "format") || read_attr_string(root, "format", path) != "shard-checkpoint")
    bad(path, "not a Shard checkpoint (no format = \"shard-checkpoint\")");
  const int version = read_attr<int>(root, "format_version", H5T_NATIVE_INT, path);
  if (version != kFormatVersion)
    bad(path, "format_version " + std::to_string(version) + " (this build reads " + std::to_string(kFormatVersion) + ")");
  Checkpoint cp;
  cp.shard_version = read_attr_string(root, "shard_version", path);
  cp.time = read_attr<double>(root, "time", H5T_NATIVE_DOUBLE, path);
  cp.step = read_attr<long long>(root, "step", H5T_NATIVE_LLONG, path);
  cp.dt = read_attr<double>(root, "dt", H5T_NATIVE_DOUBLE, path);
  const std::string geom = read_attr_string(root, "geometry", path);
  if (geom != "planar" && geom != "axisymmetric") bad(path, "geometry \"" + geom + "\"");
  cp.geometry = geom == "planar" ? Geometry::planar : Geometry::axisymmetric;
  const long long n_ll = read_attr<long long>(root, "n_owned", H5T_NATIVE_LLONG, path);
  if (n_ll < 0) bad(path, "negative n_owned");
  const auto n = static_cast<std::size_t>(n_ll);
  {
    H5 d(H5Dopen2(root, "case_toml", H5P_DEFAULT), H5Dclose);
    if (!d.ok()) bad(path, "missing dataset case_toml");
    cp.case_toml = read_string(d.get(), false, path, "case_toml");
  }
  ParticleStore& s = cp.store;
  s.has_deviator = read_attr<int>(root, "has_deviator", H5T_NATIVE_INT, path) != 0;
  s.has_damage = read_attr<int>(root, "has_damage", H5T_NATIVE_INT, path) != 0;
  // Written since plastic strain became a field of its own; before, it came with damage.
  s.has_plastic = has_attr(root, "has_plastic")
                      ? read_attr<int>(root, "has_plastic", H5T_NATIVE_INT, path) != 0
                      : s.has_damage;
  // Written since Johnson–Cook bodies carry a temperature; absent in older files: none.
  s.has_temperature = has_attr(root, "has_temperature") &&
                      read_attr<int>(root, "has_temperature", H5T_NATIVE_INT, path) != 0;
  // Written since nonlocal damage exists; absent in older files: none.
  s.has_nonlocal = has_attr(root, "has_nonlocal") &&
                   read_attr<int>(root, "has_nonlocal", H5T_NATIVE_INT, path) != 0;
  H5 g(H5Gopen2(root, "particles", H5P_DEFAULT), H5Gclose);
  if (!g.ok()) bad(path, "missing group particles");
  for (const StoreField& f : kStoreFields) {
    if (!f.state || !s.carries(f.carrier)) continue;
    const std::string name(f.name);
    s.*(f.member) = read_dataset<double>(g.get(), name.c_str(), n, H5T_NATIVE_DOUBLE, path);
  }
  for (const IdentityField& f : kIdentityFields) {
    const std::string name(f.name);
    s.*(f.member) = read_dataset<std::int32_t>(g.get(), name.c_str(), n, H5T_NATIVE_INT32, path);
  }
  s.n_owned = n;
  return cp;
}

}  // namespace shard::output
