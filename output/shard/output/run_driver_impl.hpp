#pragma once
// The run driver's implementation as a template on the simulation type, so tests can drive
// it with a scripted stand-in (tests/output/test_run_driver.cpp); run_driver.cpp
// instantiates it for shard::Simulation. `Sim` provides time(), step(), last_dt(),
// next_dt(), advance() or advance(double max_dt), scene_case(), particles(), bodies(),
// probes(), sums(), sample(const ProbeGauge&), and throws NumericalFailure from advance.
#include <omp.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shard/output/atomic_file.hpp"
#include "shard/output/checkpoint.hpp"
#include "shard/output/csv_writers.hpp"
#include "shard/output/progress.hpp"
#include "shard/output/pvd_collection.hpp"
#include "shard/output/pvtu_writer.hpp"
#include "shard/output/run_directory.hpp"
#include "shard/output/run_driver.hpp"
#include "shard/output/vtu_writer.hpp"
#include "shard/parallel/gather.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::output::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Set by SIGINT/SIGTERM while a run is in progress (run_driver.cpp).
extern volatile std::sig_atomic_t g_signal;

/// Installs the SIGINT/SIGTERM handlers for the lifetime of a run.
class SignalGuard {
 public:
  SignalGuard();
  ~SignalGuard();
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// --- ranks. A simulation with comm() may be decomposed (simulation.hpp): every rank runs the
// driver, rank 0 alone writes the run directory's shared files (case.toml, CSVs, PVD, PVTU,
// checkpoints, summary.json) and says anything; each rank writes its piece of a frame.
template <class S>
parallel::Communicator comm_of(const S& s) {
  if constexpr (requires { s.comm(); })
    return s.comm();
  else
    return {};
}
template <class S>
bool decomposed(const S& s) {
  if constexpr (requires { s.distributed(); })
    return s.distributed();
  else
    return false;
}
/// Run `f` on every rank; if it throws on any rank, every rank throws IoError with the
/// message of the lowest such rank (so an I/O failure stops all ranks, never a hang).
void collectively(const parallel::Communicator& comm, const std::function<void()>& f);

template <class S>
constexpr bool has_capped_advance = requires(S& s, double d) { s.advance(d); };

template <class S>
void advance_capped(S& s, double max_dt) {
  if constexpr (has_capped_advance<S>)
    s.advance(max_dt);
  else
    s.advance();
}

/// The cap that lands a run on `target` without a sliver step: the remainder if it fits in
/// one CFL step, half of it if it fits in two, no cap otherwise.
double step_cap(double t, double target, double dt_cfl);
/// "t has reached target": within a billionth of a step (clamped steps land within
/// round-off of their target).
inline bool reached(double t, double target, double dt) { return t >= target - 1e-9 * dt; }
/// The first due time k·interval after t (beyond the tolerance); +inf if interval <= 0.
double next_due(double t, double interval, double dt);
/// The first data row of a history.csv (restarts: the run's initial sums), if any.
std::optional<GlobalSums> first_history_row(const std::filesystem::path& p);

template <class Sim>
std::vector<std::int32_t> body_material_indices_t(const Sim& sim) {
  const auto& mats = sim.scene_case().materials;
  std::vector<std::int32_t> m;
  for (const auto& b : sim.bodies()) {
    std::int32_t k = -1;
    for (std::size_t j = 0; j < mats.size(); ++j)
      if (mats[j].name == b.material) k = static_cast<std::int32_t>(j);
    m.push_back(k);
  }
  return m;
}

template <class Sim>
std::string body_name_of(const Sim& sim, std::int64_t particle) {
  if (particle < 0) return "";
  const ParticleStore& s = sim.particles();
  for (std::size_t i = 0; i < s.n_owned; ++i)
    if (s.id[i] == particle) {
      const auto b = static_cast<std::size_t>(s.body[i]);
      return b < sim.bodies().size() ? sim.bodies()[b].name : "";
    }
  return "";
}

/// Everything a run writes, in one place.
template <class Sim>
class RunOutput {
 public:
  RunOutput(Sim& sim, const RunOptions& opt, Progress& progress)
      : sim_(sim), c_(sim.scene_case()), rd_(opt.out_dir), pvd_(rd_.pvd()), progress_(progress),
        body_material_(body_material_indices_t(sim)), comm_(comm_of(sim)), root_(comm_.is_root()) {
    collectively(comm_, [&] {
      if (root_) open(opt);
    });
    frames_ = static_cast<std::size_t>(comm_.broadcast_value(static_cast<std::int64_t>(frames_), 0));
  }

  void open(const RunOptions& opt) {
    rd_.create();
    if (!opt.restarted) rd_.clear_previous_outputs();
    write_file_atomically(rd_.case_toml(), c_.as_run_toml);
    const double t0 = sim_.time();
    if (opt.restarted) {
      std::error_code ec;
      if (std::filesystem::exists(rd_.pvd(), ec)) {
        pvd_ = PvdCollection::load(rd_.pvd());
        pvd_.truncate_after(t0 + 1e-9 * std::max(sim_.last_dt(), 0.0));
      }
      rd_.remove_frames_from(pvd_.entries().size());
      frames_ = pvd_.entries().size();
      pvd_.write();
      initial_from_history_ = first_history_row(rd_.history_csv());
      history_ = std::make_unique<CsvFile>(rd_.history_csv(), history_csv_header(sim_.scene_case().scene.geometry), t0);
      for (const auto& g : sim_.probes())
        probes_.push_back(std::make_unique<CsvFile>(rd_.probe_csv(g.name), probe_csv_header(), t0));
    } else {
      history_ = std::make_unique<CsvFile>(rd_.history_csv(), history_csv_header(sim_.scene_case().scene.geometry));
      for (const auto& g : sim_.probes())
        probes_.push_back(std::make_unique<CsvFile>(rd_.probe_csv(g.name), probe_csv_header()));
    }
  }

  std::size_t frames() const { return frames_; }
  std::int64_t last_frame_step() const { return last_frame_step_; }
  std::int64_t last_sample_step() const { return last_sample_step_; }
  std::int64_t last_checkpoint_step() const { return last_checkpoint_step_; }
  const std::optional<GlobalSums>& initial_from_history() const { return initial_from_history_; }
  const RunDirectory& dir() const { return rd_; }

  void frame() {
    const std::size_t k = frames_;
    VtuFrame f;
    f.time = sim_.time();
    f.step = sim_.step();
    f.fields = c_.output.fields;
    f.body_material = body_material_;
    for (const auto& b : sim_.bodies()) f.body_names.push_back(b.name);
    for (const auto& m : c_.materials) f.material_names.push_back(m.name);
    f.geometry = c_.scene.geometry;
    const bool pieces = decomposed(sim_);
    const std::filesystem::path path = rd_.frame(k, pieces);
    // Each rank its piece, then rank 0 the .pvtu that lists them and the .pvd.
    collectively(comm_, [&] {
      if (pieces) write_vtu(piece_path(path, comm_.rank()), sim_.particles(), f);
      else if (root_) write_vtu(path, sim_.particles(), f);
    });
    collectively(comm_, [&] {
      if (!root_) return;
      if (pieces) write_pvtu(path, comm_.size(), f);
      pvd_.add(f.time, RunDirectory::frame_relative(k, pieces));
      flush();
    });
    ++frames_;
    last_frame_step_ = f.step;
    if (root_) progress_.frame(k, f.time, f.step, sim_.last_dt());
  }

  void sample() {
    // Collective sums and probe averages (the serial values on every rank count).
    const GlobalSums g = sim_.sums();
    std::vector<ProbeSample> p;
    for (const auto& gauge : sim_.probes()) p.push_back(sim_.sample(gauge));
    collectively(comm_, [&] {
      if (!root_) return;
      write_history_row(*history_, sim_.time(), sim_.step(), sim_.last_dt(), g);
      for (std::size_t i = 0; i < probes_.size(); ++i) write_probe_row(*probes_[i], sim_.time(), p[i]);
    });
    last_sample_step_ = sim_.step();
  }

  void checkpoint() {
    // A decomposed run writes one file collectively (parallel HDF5, checkpoint.hpp): each
    // rank its block of ids; the file a serial run writes, readable on any rank count.
    collectively(comm_, [&] {
      if (!root_) return;
      std::error_code ec;
      std::filesystem::create_directories(rd_.checkpoints_dir(), ec);
      if (ec) throw IoError("cannot create " + rd_.checkpoints_dir().string() + ": " + ec.message());
    });
    const std::filesystem::path path = rd_.checkpoint(sim_.time());
    collectively(comm_, [&] {
      if (decomposed(sim_))
        write_checkpoint(path, comm_, sim_.particles(), sim_.time(), sim_.step(), sim_.last_dt(), c_.scene.geometry,
                         c_.as_run_toml);
      else if (root_)
        write_checkpoint(path, sim_.particles(), sim_.time(), sim_.step(), sim_.last_dt(), c_.scene.geometry,
                         c_.as_run_toml);
    });
    last_checkpoint_step_ = sim_.step();
  }

  void flush() {
    if (!root_) return;
    history_->flush();
    for (auto& p : probes_) p->flush();
  }
  void close() {
    collectively(comm_, [&] {
      if (!root_) return;
      history_->close();
      for (auto& p : probes_) p->close();
    });
  }
  void summary(const RunSummary& s) {
    collectively(comm_, [&] {
      if (root_) write_summary(rd_.summary_json(), s);
    });
  }

 private:
  Sim& sim_;
  const Case& c_;
  RunDirectory rd_;
  PvdCollection pvd_;
  Progress& progress_;
  std::vector<std::int32_t> body_material_;
  std::unique_ptr<CsvFile> history_;
  std::vector<std::unique_ptr<CsvFile>> probes_;
  std::int64_t last_frame_step_ = -1, last_sample_step_ = -1, last_checkpoint_step_ = -1;
  std::optional<GlobalSums> initial_from_history_;
  parallel::Communicator comm_;
  bool root_ = true;
  std::size_t frames_ = 0;  // frames listed in the .pvd (rank 0 keeps the .pvd)
};

template <class Sim>
RunResult run_to_end_impl(Sim& sim, const RunOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Case& c = sim.scene_case();
  const double t_end = c.scene.end_time;
  const std::int64_t step0 = sim.step();

  if constexpr (requires { sim.distribute(); }) sim.distribute();
  const parallel::Communicator comm = comm_of(sim);
  RunResult res;
  RunSummary& sum = res.summary;
  sum.version = SHARD_VERSION;
  sum.title = c.scene.title;
  sum.case_path = c.path;
  sum.particles = sim.particles().n_owned;
  if constexpr (requires { sim.global_particles(); }) sum.particles = sim.global_particles();
  sum.threads = omp_get_max_threads();
  sum.ranks = comm.size();
  sum.end_time = t_end;
  sum.initial = sim.sums();
  sum.geometry = c.scene.geometry;
  sum.scope = conservation_scope(c);

  // Rank 0 speaks for every rank; the others keep quiet, even about failures.
  Progress progress(comm.is_root() ? Progress::detect(opt.quiet, opt.log) : Progress::Mode::quiet,
                    sim.time(), t_end, sum.particles, opt.log);
  auto say = [&](const std::string& line, bool always = false) {
    if (comm.is_root()) progress.message(line, always);
  };
  SignalGuard signals;
  std::unique_ptr<RunOutput<Sim>> out;

  auto finish_summary = [&](const std::string& status) {
    sum.status = status;
    sum.steps = sim.step() - step0;
    sum.final_step = sim.step();
    sum.final_time = sim.time();
    sum.final_ = sim.sums();
    sum.frames = out ? out->frames() : 0;
    if constexpr (requires { sim.contact_impulses(); }) sum.contact_impulses = sim.contact_impulses();
    if constexpr (requires { sim.domain_stats(); })
      if (decomposed(sim)) {
        const parallel::DomainStats d = sim.domain_stats();
        RankTraffic t;
        t.owned = static_cast<double>(d.owned);
        t.halo_rows = static_cast<double>(d.halo_rows);
        t.halo_sent = static_cast<double>(d.halo_sent);
        t.rebalances = static_cast<double>(d.rebalances);
        t.halo_bytes = static_cast<double>(d.state.bytes + d.gradients.bytes);
        t.halo_seconds = d.state.seconds + d.gradients.seconds;
        t.rebalance_bytes = static_cast<double>(d.migration.bytes + d.halo_build.bytes);
        t.rebalance_seconds = d.rebalance_seconds;
        t.contact_seconds = d.contact.seconds;
        t.cost = static_cast<double>(d.weight);
        sum.rank_traffic = comm.gather(std::vector<RankTraffic>{t});
      }
    sum.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  auto io_failure = [&](const std::string& what) {
    progress.finish();
    say("shard: I/O failure: " + what, true);
    res.exit_code = exit_io_failure;
    if (out) {
      try {  // best effort: the disk may be the problem
        finish_summary("io_error");
        sum.failure = FailureInfo{what, -1, "", "", 0, sim.step(), sim.time()};
        out->summary(sum);
      } catch (...) {
      }
    }
    return res;
  };

  try {
    out = std::make_unique<RunOutput<Sim>>(sim, opt, progress);
    if (opt.restarted && out->initial_from_history()) sum.initial = *out->initial_from_history();
    if (!opt.restarted || out->frames() == 0) out->frame();
    if (!opt.restarted) out->sample();
  } catch (const std::exception& e) {
    return io_failure(e.what());
  }

  const double fi = c.output.interval, hi = c.output.history_interval, ci = c.output.checkpoint_interval;
  double next_frame = next_due(sim.time(), fi, sim.last_dt());
  double next_hist = next_due(sim.time(), hi, sim.last_dt());
  double next_ckpt = next_due(sim.time(), ci, sim.last_dt());
  std::optional<FailureInfo> failure;
  bool interrupted = false;

  try {
    while (!reached(sim.time(), t_end, sim.last_dt())) {
      if (comm.any(g_signal != 0)) {  // every rank stops at the same step
        interrupted = true;
        break;
      }
      try {
        double cap = kInf;
        if constexpr (has_capped_advance<Sim>) cap = step_cap(sim.time(), std::min(t_end, next_frame), sim.next_dt());
        advance_capped(sim, cap);
      } catch (const NumericalFailure& e) {
        failure = FailureInfo{e.what(), e.particle, e.body, e.field, e.value, e.step, e.time};
        if (failure->body.empty()) failure->body = body_name_of(sim, e.particle);
        break;
      } catch (const std::exception& e) {
        failure = FailureInfo{e.what(), -1, "", "", 0, sim.step() + 1, sim.time()};
        break;
      }
      const double t = sim.time(), dt = sim.last_dt();
      progress.step(t, sim.step(), dt);
      if (hi <= 0 || reached(t, next_hist, dt)) {
        out->sample();
        next_hist = next_due(t, hi, dt);
      }
      if (fi > 0 && reached(t, next_frame, dt)) {
        out->frame();
        next_frame = next_due(t, fi, dt);
      }
      if (ci > 0 && reached(t, next_ckpt, dt)) {
        out->checkpoint();
        next_ckpt = next_due(t, ci, dt);
      }
    }
    // The last good state is always sampled and framed, and, after a completed or an
    // interrupted run, checkpointed (so `shard run --resume` can continue or extend it).
    if (out->last_sample_step() != sim.step()) out->sample();
    if (out->last_frame_step() != sim.step()) out->frame();
    if (!failure && out->last_checkpoint_step() != sim.step()) out->checkpoint();
    progress.finish();
    if (failure) {
      say("shard: " + describe_failure(*failure), true);
      try {
        if (out->last_checkpoint_step() != sim.step()) out->checkpoint();
        say("shard: last good state (t = " + format_time(sim.time()) + ", step " +
                std::to_string(sim.step()) + ") kept in " +
                out->dir().frame(out->frames() - 1, decomposed(sim)).string() + " and " +
                out->dir().checkpoint(sim.time()).string());  // not with --quiet
      } catch (const std::exception& e) {
        say("shard: could not write the failure checkpoint: " + std::string(e.what()), true);
      }
    }
    out->close();
    finish_summary(failure ? "failed" : interrupted ? "interrupted" : "completed");
    sum.failure = failure;
    out->summary(sum);
  } catch (const std::exception& e) {
    return io_failure(e.what());
  }

  if (failure) {
    res.exit_code = exit_numerical_failure;
  } else if (interrupted) {
    say("shard: interrupted at t = " + format_time(sim.time()) + ", step " +
                         std::to_string(sim.step()) + "; final frame, checkpoint and summary written; continue with: shard run --resume " +
                         opt.out_dir.string(),
                     true);
    res.exit_code = exit_interrupted;
  } else {
    char buf[512];
    const double pps = sum.wall_seconds > 0 ? static_cast<double>(sum.particles) * static_cast<double>(sum.steps) / sum.wall_seconds : 0.0;
    std::snprintf(buf, sizeof buf, "done: t = %s, %lld steps, %zu frames, %s wall, %.3g Mparticle-steps/s -> %s",
                  format_time(sim.time()).c_str(), static_cast<long long>(sum.steps), sum.frames,
                  format_duration(sum.wall_seconds).c_str(), 1e-6 * pps, opt.out_dir.string().c_str());
    say(buf);
    res.exit_code = exit_ok;
  }
  return res;
}

}  // namespace shard::output::detail
