// shard run CASE.toml [--out DIR] [--set KEY=VALUE ...] [--threads N] [--balance count|cost] [--restart FILE.h5] [--force] [--quiet]
// shard run --resume DIR [--set KEY=VALUE ...] [--threads N] [--quiet]
//
// Every input is validated before anything is created: the case and its overrides (parser),
// the thread count, the restart checkpoint (read in full, its case compared key by key with
// this one, matched against the built scene), the output fields and the run directory, which
// a fresh run replaces only with --force. Only then does the run driver write into DIR.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli_support.hpp"
#include "commands.hpp"
#include "run_estimate.hpp"
#include "run_setup.hpp"
#include "shard/output/atomic_file.hpp"
#include "shard/output/checkpoint.hpp"
#include "shard/output/progress.hpp"
#include "shard/output/run_directory.hpp"
#include "shard/output/run_driver.hpp"
#include "shard/scene/case_diff.hpp"
#include "shard/scene/toml_text.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::app {

namespace fs = std::filesystem;
using namespace shard::output;

namespace {

// What --resume DIR stands for: DIR/case.toml, DIR's newest checkpoint, output into DIR.
struct Resume {
  std::string case_file;
  std::string checkpoint;
};

Resume resolve_resume(const RunArgs& a) {
  const std::string& dir = *a.resume;
  auto conflict = [&](const std::string& opt, const std::string& value, const std::string& why) {
    input_error("command line", opt, value, why);
  };
  if (!a.case_file.empty())
    conflict("CASE", a.case_file, "--resume takes the case from " + dir + "/case.toml: give CASE or --resume, not both");
  if (a.restart) conflict("--restart", *a.restart, "--resume takes the newest checkpoint of " + dir + ": give one of the two");
  if (a.out) conflict("--out", *a.out, "--resume continues " + dir + " in place");
  if (a.force) conflict("--force", "", "--resume never replaces a run; drop --force");
  std::error_code ec;
  const RunDirectory rd(dir);
  if (!fs::is_directory(dir, ec)) conflict("--resume", dir, "no such directory");
  if (!fs::is_regular_file(rd.case_toml(), ec))
    conflict("--resume", dir, "no case.toml here: not a run directory");
  const auto ck = rd.newest_checkpoint();
  if (!ck)
    conflict("--resume", dir,
             "holds no checkpoint (checkpoints/t_*.h5) to resume from; to run it again from t = 0: "
             "shard run " + rd.case_toml().string() + " --out " + dir + " --force");
  return {rd.case_toml().string(), ck->string()};
}

// The run directory of a checkpoint DIR/checkpoints/t_….h5 (for messages).
std::string run_dir_of(const std::string& checkpoint) {
  return fs::path(checkpoint).parent_path().parent_path().string();
}

}  // namespace

int run_command(const RunArgs& a) {
  if (a.threads && *a.threads < 1)
    input_error("command line", "--threads", std::to_string(*a.threads), "must be a positive integer");
  if (a.balance && *a.balance != "count" && *a.balance != "cost")
    input_error("command line", "--balance", *a.balance, "must be count or cost");

  std::optional<Resume> resume;
  if (a.resume) resume = resolve_resume(a);
  const std::string case_file = resume ? resume->case_file : a.case_file;
  if (case_file.empty()) input_error("command line", "CASE", "(missing)", "give a case file, or --resume RUN_DIR");
  const std::optional<std::string> restart = resume ? std::optional(resume->checkpoint) : a.restart;
  const char* restart_opt = resume ? "--resume" : "--restart";
  const std::string restart_value = resume ? *a.resume : a.restart.value_or("");

  // --out (or the resumed directory) is recorded in the case as run (DIR/case.toml) as
  // output.directory, passed to the parser as one more override, quoted as a TOML string so
  // any path is taken verbatim.
  std::vector<std::string> sets = a.sets;
  const std::optional<std::string> out = resume ? a.resume : a.out;
  if (out) sets.push_back("output.directory=" + shard::toml_string(*out));
  Case c = load_case(case_file, sets);
  const fs::path out_dir = out ? fs::path(*out) : fs::path(c.output.directory);
  check_run_directory(c, out_dir, a.out.has_value());

  // A fresh run never replaces another run's files without --force.
  if (!restart && !a.force) {
    const auto files = RunDirectory(out_dir).run_files();
    if (!files.empty()) {
      std::string list;
      for (std::size_t k = 0; k < files.size() && k < 4; ++k) list += (k ? ", " : "") + files[k];
      if (files.size() > 4) list += ", …";
      const std::string why = "already holds a run (" + list + "); add --force to replace it, or continue it with: shard run --resume " +
                              out_dir.string();
      if (a.out) input_error("command line", "--out", out_dir.string(), why);
      input_error(c.path, "output.directory", out_dir.string(), why);
    }
  }

  std::optional<Checkpoint> cp;
  std::vector<CaseDifference> differences;
  if (restart) {
    std::error_code ec;
    if (!fs::is_regular_file(*restart, ec)) input_error("command line", restart_opt, restart_value, "no such file");
    try {
      cp = read_checkpoint(*restart);
    } catch (const IoError& e) {
      input_error("command line", restart_opt, restart_value, e.what());
    }
    if (!cp->case_toml.empty()) {
      differences = case_differences(cp->case_toml, c.as_run_toml);
      const std::string physics = describe_differences(differences, true);
      if (!physics.empty())
        input_error("command line", restart_opt, *restart,
                    "written for a different case: " + physics +
                        (resume ? "; these come from --set: drop them to resume the run as it was"
                                : "; to continue that run: shard run --resume " + run_dir_of(*restart) +
                                      " (its own case.toml); to run this case from t = 0, drop --restart"));
    }
    if (!(cp->time < c.scene.end_time)) {
      const std::string at = "the checkpoint " + *restart + " is already at t = " + format_time(cp->time);
      input_error(c.path, "scene.end_time", format_time(c.scene.end_time),
                  at + (resume ? "; to run further: shard run --resume " + *a.resume + " --set scene.end_time=\"…\"" : ""));
    }
  }

  if (a.threads) omp_set_num_threads(*a.threads);

  // Under mpirun every rank builds the whole scene (and restores the checkpoint into it);
  // the run driver then splits it over the ranks (simulation.hpp).
  const parallel::Communicator world = parallel::Communicator::world();
  std::unique_ptr<Simulation> sim_ptr = build_simulation(c, world);
  Simulation& sim = *sim_ptr;
  if (a.balance) sim.set_balance(*a.balance == "cost" ? parallel::Balance::cost : parallel::Balance::count);
  if (cp) {
    try {
      restore_checkpoint(sim, *cp);
    } catch (const CheckpointMismatch& e) {
      input_error("command line", restart_opt, *restart, e.what());
    }
  }

  // Everything is valid: say what was accepted with a word, then run.
  print_warnings(c);
  if (!cp)
    for (const auto& w : plausibility_warnings(c, estimate_run(c, sim))) print_error("warning: " + w);
  if (cp && !a.quiet && world.is_root()) {
    std::fprintf(stderr, "shard: continuing from %s (t = %s, step %lld)\n", restart->c_str(),
                 format_time(cp->time).c_str(), static_cast<long long>(cp->step));
    const std::string changed = describe_differences(differences, false, 8);
    if (!changed.empty()) std::fprintf(stderr, "shard: note: changed since the checkpoint: %s\n", changed.c_str());
  }

  RunOptions opt;
  opt.out_dir = out_dir;
  opt.quiet = a.quiet;
  opt.restarted = cp.has_value();
  return run_to_end(sim, opt).exit_code;
}

}  // namespace shard::app
