// Benchmark (not a test): whole predictor–corrector steps on the project's real scenes and on
// an elastic collision scaled to N particles. Reports particle-steps per second and memory
// per particle; `run_benchmarks.sh` runs the whole matrix into figures/benchmarks.csv.
//
//   bench_scenes [--scene glass|bc4|elastic|all] [--particles N] [--threads 1|2]
//                [--steps S] [--warmup W] [--csv FILE] [--cases DIR]
//
// Scenes:
//   glass    cases/glass_rod_pair.toml as written: axisymmetric, Δ = 0.1 mm, 100 000
//            particles, soda-lime glass (JH-2 EOS + strength + damage), MUSCL.
//   bc4      cases/bc4.toml as written: planar 1D-strain strip, Δ = 10 µm, 20 000 particles,
//            B4C (JH-2) flyer and target, LiF (Mie–Grüneisen, von Mises) window, MUSCL.
//   elastic  two linear-elastic blocks colliding at ±100 m/s (the scene bench_step times:
//            the tests' elastic_material, planar, MUSCL), scaled to N = 1e4, 3e4, 1e5, 3e5,
//            1e6 particles, or only to --particles N.
// The case files go through the library's own parser (parse_case_file with the material
// library) and Simulation, exactly as `shard run` builds them; nothing is written to disk.
//
// Timing: W warm-up steps (default 3: pair-list and buffer sizes settle, pages are touched),
// then S timed steps (default 20) of Simulation::advance(). particle-steps/s = N S / seconds.
// The steps are the first of the run (t = 0 onwards): the glass and B4C scenes are still
// intact there, so JH-2 damage work is at its cheapest and the CFL step is the initial one.
//
// Memory, two measures (bytes per owned particle):
//   bytes_per_particle            the particle store's own arrays (ParticleStore::bytes():
//                                 vector capacities, owned + ghost entries). Leaves out the
//                                 cell list, pair list, rate and gradient buffers.
//   peak_rss_bytes_per_particle   the process's peak resident set (getrusage ru_maxrss)
//                                 after the timed steps minus the peak before the scene was
//                                 built, divided by N: everything the scene costs, including
//                                 the neighbour structures and per-thread buffers. A peak is
//                                 monotone over a process, so this is only meaningful for the
//                                 first configuration a process runs; later ones report nan
//                                 (run_benchmarks.sh runs one configuration per process).
//
// Output: one line per configuration on stdout; with --csv FILE, one row appended per
// configuration (header written if the file is new or empty):
//   scene, particles, threads, steps, seconds, particle_steps_per_second, bytes_per_particle,
//   peak_rss_bytes_per_particle
// Exit status 0; 2 for bad arguments or a case that does not parse.
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "elastic_collision.hpp"
#include "shard/scene/case_parser.hpp"
#include "shard/scene/input_error.hpp"
#include "shard/scene/material_file.hpp"
#include "shard/simulation/simulation.hpp"

#ifndef SHARD_BENCH_CASES_DIR
#define SHARD_BENCH_CASES_DIR "cases"
#endif

using namespace shard;
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kElasticSizes[] = {10000, 30000, 100000, 300000, 1000000};

struct Options {
  std::string scene = "all";
  std::size_t particles = 0;  // elastic only; 0 = every size of kElasticSizes
  int threads = 1;
  int steps = 20;
  int warmup = 3;
  std::string csv;
  fs::path cases = SHARD_BENCH_CASES_DIR;
};

struct Measurement {
  std::string scene;
  std::size_t particles = 0;
  int threads = 0, steps = 0;
  double seconds = 0, store_bytes_per_particle = 0, rss_bytes_per_particle = 0;
  double rss_built_bytes_per_particle = 0;  // the same peak right after the scene was built
  double interaction_bytes_per_particle = 0;  // neighbour lists and pair inputs
  StepProfile profile;           // the timed steps' phases (step_profile.hpp)
  double builds_per_step = 0;    // neighbour-list rebuilds per timed step
  double listed = 0, active = 0, pairs = 0; // neighbour slots per particle: listed (with the skin), in support; pairs in support
  double particle_steps_per_second() const {
    return static_cast<double>(particles) * steps / seconds;
  }
};

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "bench_scenes: %s\n", message.c_str());
  std::fprintf(stderr,
               "usage: bench_scenes [--scene glass|bc4|elastic|all] [--particles N] [--threads 1|2]\n"
               "                    [--steps S] [--warmup W] [--csv FILE] [--cases DIR]\n");
  std::exit(2);
}

long parse_positive(const std::string& flag, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);  // accepts 1e5
  if (end == text || *end != '\0' || !(v >= 1) || v != std::floor(v) || v > 1e12)
    usage_error(flag + " must be a positive integer, not '" + text + "'");
  return static_cast<long>(v);
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage_error("missing value after " + a);
    const char* v = argv[++i];
    if (a == "--scene") o.scene = v;
    else if (a == "--particles") o.particles = static_cast<std::size_t>(parse_positive(a, v));
    else if (a == "--threads") o.threads = static_cast<int>(parse_positive(a, v));
    else if (a == "--steps") o.steps = static_cast<int>(parse_positive(a, v));
    else if (a == "--warmup") o.warmup = std::atoi(v) >= 0 ? std::atoi(v) : 0;
    else if (a == "--csv") o.csv = v;
    else if (a == "--cases") o.cases = v;
    else usage_error("unknown argument " + a);
  }
  if (o.scene != "glass" && o.scene != "bc4" && o.scene != "elastic" && o.scene != "all")
    usage_error("--scene must be glass, bc4, elastic or all, not '" + o.scene + "'");
  return o;
}

/// A case file from cases/, parsed by the library as `shard run` parses it (no overrides).
Case case_from_file(const fs::path& file) {
  try {
    return parse_case_file(file, {}, load_material_library());
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_scenes: %s\n", e.what());
    std::exit(2);
  }
}

/// Peak resident set size of this process so far, bytes (Linux reports ru_maxrss in KiB).
double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

Measurement measure(const std::string& name, const Case& c, const Options& o, bool rss_valid) {
  const double rss0 = peak_rss_bytes();
  omp_set_num_threads(o.threads);
  Simulation sim(c);
  const double rss_built = peak_rss_bytes();
  for (int k = 0; k < o.warmup; ++k) sim.advance();
  const StepProfile p0 = sim.profile();
  const std::size_t b0 = sim.neighbour_builds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < o.steps; ++k) sim.advance();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Measurement m;
  m.scene = name;
  m.particles = sim.particles().n_owned;
  m.threads = o.threads;
  m.steps = o.steps;
  m.seconds = seconds;
  const StepProfile& p1 = sim.profile();
  m.profile = {p1.neighbours - p0.neighbours, p1.pack - p0.pack, p1.gradients - p0.gradients,
               p1.pairs - p0.pairs, p1.materials - p0.materials, p1.other - p0.other};
  m.builds_per_step = static_cast<double>(sim.neighbour_builds() - b0) / o.steps;
  const NeighbourStats ns = sim.neighbour_stats();
  m.listed = ns.listed_per_particle;
  m.active = ns.active_per_particle;
  m.pairs = ns.pairs_per_particle;
  const auto n = static_cast<double>(m.particles);
  m.store_bytes_per_particle = static_cast<double>(sim.particles().bytes()) / n;
  m.rss_bytes_per_particle =
      rss_valid ? (peak_rss_bytes() - rss0) / n : std::numeric_limits<double>::quiet_NaN();
  m.rss_built_bytes_per_particle = rss_valid ? (rss_built - rss0) / n : std::numeric_limits<double>::quiet_NaN();
  m.interaction_bytes_per_particle = static_cast<double>(sim.interaction_bytes()) / n;
  return m;
}

void append_csv(const std::string& file, const Measurement& m) {
  std::error_code ec;
  const bool fresh = !fs::exists(file, ec) || fs::file_size(file, ec) == 0;
  std::FILE* f = std::fopen(file.c_str(), "a");
  if (!f) {
    std::fprintf(stderr, "bench_scenes: cannot append to %s\n", file.c_str());
    std::exit(2);
  }
  if (fresh)
    std::fprintf(f, "scene,particles,threads,steps,seconds,particle_steps_per_second,bytes_per_particle,"
                    "peak_rss_bytes_per_particle\n");
  std::fprintf(f, "%s,%zu,%d,%d,%.6g,%.6g,%.1f,%.1f\n", m.scene.c_str(), m.particles, m.threads, m.steps,
               m.seconds, m.particle_steps_per_second(), m.store_bytes_per_particle, m.rss_bytes_per_particle);
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse_options(argc, argv);

  // (name, case) of every configuration asked for; elastic cases are built lazily below so a
  // 1e6-particle Case is not held while the others run.
  std::vector<std::string> names;
  if (o.scene == "glass" || o.scene == "all") names.push_back("glass");
  if (o.scene == "bc4" || o.scene == "all") names.push_back("bc4");
  std::vector<std::size_t> sizes;
  if (o.scene == "elastic" || o.scene == "all") {
    if (o.particles) sizes.push_back(o.particles);
    else sizes.assign(std::begin(kElasticSizes), std::end(kElasticSizes));
  }

  std::printf("%-8s %10s %7s %6s %10s %16s %12s %14s\n", "scene", "particles", "threads", "steps",
              "seconds", "particle-steps/s", "store B/p", "peak RSS B/p");
  bool first = true;
  auto report = [&](const Measurement& m) {
    std::printf("%-8s %10zu %7d %6d %10.3f %16.4e %12.1f %14.1f\n", m.scene.c_str(), m.particles, m.threads,
                m.steps, m.seconds, m.particle_steps_per_second(), m.store_bytes_per_particle,
                m.rss_bytes_per_particle);
    const StepProfile& p = m.profile;
    const double T = p.total() > 0 ? p.total() : 1.0;
    std::printf("         phases: neighbours %.1f%%, pack %.1f%%, gradients %.1f%%, pairs %.1f%%, materials %.1f%%, "
                "other %.1f%%; %.2f rebuilds/step; slots/particle %.1f listed, %.1f in support (%.1f pairs)\n",
                100 * p.neighbours / T, 100 * p.pack / T, 100 * p.gradients / T, 100 * p.pairs / T,
                100 * p.materials / T, 100 * p.other / T, m.builds_per_step, m.listed, m.active, m.pairs);
    std::printf("         memory: peak RSS %.0f B/p after the build, %.0f after the steps; neighbour lists "
                "and pair inputs %.0f B/p\n",
                m.rss_built_bytes_per_particle, m.rss_bytes_per_particle, m.interaction_bytes_per_particle);
    std::fflush(stdout);
    if (!o.csv.empty()) append_csv(o.csv, m);
    first = false;
  };
  for (const auto& name : names) {
    const fs::path file = o.cases / (name == "glass" ? "glass_rod_pair.toml" : "bc4.toml");
    report(measure(name, case_from_file(file), o, first));
  }
  for (std::size_t n : sizes) report(measure("elastic", bench::elastic_collision(n), o, first));
  if (names.size() + sizes.size() > 1)
    std::fprintf(stderr, "bench_scenes: peak RSS per particle is valid for the first configuration only "
                         "(nan for the others); run one configuration per process for all of them\n");
  return 0;
}
