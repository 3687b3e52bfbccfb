// shard_cfl_beyond CASE OUT_DIR CFL [KEY=VALUE ...]
//
// Test harness (not a user tool): run CASE with the Courant number replaced by CFL, which may
// lie beyond the (0, 0.9] that the case parser accepts (`shard run --set numerics.cfl=2` is an
// input error, exit 2). Everything else is `shard run CASE --out OUT_DIR --set KEY=VALUE…
// --threads 1 --quiet`: the same parser for the case and its overrides, the same scene
// builder, and the same run driver writing the run directory, so a numerical failure exits 3
// with the one-line diagnosis and keeps the last good frame and a checkpoint. case.toml in
// the run directory records the CFL actually used. The CFL sweep (run_sweep.py) uses it to
// find where the scheme breaks, and CTest runs it once well above that limit.
#include <omp.h>

#include <cstdio>
#include <exception>
#include <regex>
#include <string>
#include <vector>

#include "shard/output/run_directory.hpp"
#include "shard/output/run_driver.hpp"
#include "shard/scene/case_parser.hpp"
#include "shard/scene/material_file.hpp"
#include "shard/scene/toml_text.hpp"
#include "shard/simulation/simulation.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s CASE OUT_DIR CFL [KEY=VALUE ...]\n", argv[0]);
    return 2;
  }
  const std::string case_file = argv[1], out_dir = argv[2];
  double cfl = 0;
  try {
    cfl = std::stod(argv[3]);
  } catch (const std::exception&) {
  }
  if (!(cfl > 0)) {
    std::fprintf(stderr, "shard_cfl_beyond: CFL must be a positive number, got %s\n", argv[3]);
    return 2;
  }
  std::vector<std::string> sets(argv + 4, argv + argc);
  sets.push_back("output.directory=" + shard::toml_string(out_dir));
  try {
    shard::Case c = shard::parse_case_file(case_file, sets, shard::load_material_library());
    c.numerics.cfl = cfl;  // past the parser's bound on purpose
    char buf[64];
    std::snprintf(buf, sizeof buf, "cfl = %.17g  # set by shard_cfl_beyond", cfl);
    c.as_run_toml = std::regex_replace(c.as_run_toml, std::regex("\ncfl = [^\n]*"), "\n" + std::string(buf));
    const shard::output::RunDirectory rd(out_dir);
    if (const auto problem = rd.check()) {
      std::fprintf(stderr, "shard_cfl_beyond: %s: %s\n", out_dir.c_str(), problem->c_str());
      return 2;
    }
    omp_set_num_threads(1);
    shard::Simulation sim(c);
    shard::output::RunOptions opt;
    opt.out_dir = out_dir;
    opt.quiet = true;
    return shard::output::run_to_end(sim, opt).exit_code;
  } catch (const shard::InputError& e) {
    std::fprintf(stderr, "shard: %s\n", e.what());
    return 2;
  } catch (const shard::NumericalFailure& e) {  // at t = 0 (scene building)
    std::fprintf(stderr, "shard: %s\n", e.what());
    return 3;
  }
}
