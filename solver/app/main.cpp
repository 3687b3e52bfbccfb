// shard: the command-line front end (interface.md "Command line"). Parses the arguments with
// CLI11 and hands them to one subcommand; every error is one stderr line and an exit status.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <string>

#include "cli_support.hpp"
#include "commands.hpp"
#include "mpi_session.hpp"
#include "shard/output/run_driver.hpp"

namespace {

using shard::output::exit_input_error;

// CLI11's own messages can span lines; keep ours to one.
int cli_error(const CLI::Error& e) {
  std::string what = e.what();
  shard::app::print_error(what + " (run 'shard --help')");
  return exit_input_error;
}

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun: MPI for the life of the command (every rank parses and validates the same
  // input, so a bad input ends every rank with the same status; rank 0 prints it).
  const shard::app::MpiSession mpi(argc, argv);
  CLI::App app{"Shard " SHARD_VERSION ": contact SPH for shock loading and brittle failure of solids",
               "shard"};
  app.set_version_flag("--version", std::string("shard ") + SHARD_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);

  shard::app::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Run a case to its end time and write the run directory");
  run_cmd->add_option("CASE", run.case_file, "Case file (TOML); not with --resume");
  run_cmd->add_option("--out", run.out, "Run directory (default: [output].directory or runs/<case stem>)");
  run_cmd->add_option("--set", run.sets, "Override a case key: --set scene.spacing=\"20 um\" (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set, so CASE may follow
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)");
  run_cmd->add_option("--balance", run.balance,
                      "Under mpirun: split the scene by particle count (default) or by cost (listed neighbours + per-particle work)")
      ->type_name("count|cost");
  run_cmd->add_option("--restart", run.restart, "Continue from an HDF5 checkpoint of this case");
  run_cmd->add_option("--resume", run.resume, "Continue the run in RUN_DIR from its case.toml and newest checkpoint")
      ->type_name("RUN_DIR");
  run_cmd->add_flag("--force", run.force, "Replace an existing run directory");
  run_cmd->add_flag("--quiet,-q", run.quiet, "No progress output");

  shard::app::CheckArgs check;
  auto* check_cmd = app.add_subcommand("check", "Validate a case; print bodies, particles, estimated steps, wall time, memory and disk");
  check_cmd->add_option("CASE", check.case_file, "Case file (TOML)")->required();
  check_cmd->add_option("--set", check.sets, "Override a case key (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);  // one KEY=VALUE per --set, so CASE may follow
  check_cmd->add_option("--threads", check.threads, "OpenMP threads for the measured rate (as for run)");

  shard::app::MaterialsArgs materials;
  auto* mat_cmd = app.add_subcommand("materials", "List the material library, or print one material");
  mat_cmd->add_option("NAME", materials.name, "Material to print");

  shard::app::KeysArgs keys;
  auto* keys_cmd = app.add_subcommand("keys", "List every case and material key: kind, unit, default, meaning");
  keys_cmd->add_option("TABLE", keys.table, "Only this table (scene, numerics, output, body, wall, probe, material)");
  keys_cmd->add_flag("--markdown", keys.markdown, "Print the Markdown reference (docs/keys.md)");

  shard::app::PointArgs point;
  auto* point_cmd = app.add_subcommand("point", "Drive one material point through a strain path");
  point_cmd->add_option("MATERIAL", point.material, "Material name")->required();
  point_cmd->add_option("--materials", point.materials_file, "Extra material file (TOML) searched before the library");
  point_cmd->add_option("--path", point.path, "uniaxial_strain | hydrostatic | pure_shear")
      ->capture_default_str();
  point_cmd->add_option("--strain", point.strain, "Peak strain (compressive positive), e.g. 0.05")->required();
  point_cmd->add_flag("--unload", point.unload, "Return to zero strain after loading");
  point_cmd->add_option("--steps", point.steps, "Steps of the loading (and of the unloading)")->capture_default_str();
  point_cmd->add_option("--rate", point.rate, "Strain rate, 1/s")->capture_default_str();
  point_cmd->add_option("--jh2-update", point.jh2_update, "explicit | iterative")->capture_default_str();
  point_cmd->add_option("--temperature", point.temperature, "Initial temperature of a Johnson-Cook point, K (default: its T_room)");
  point_cmd->add_option("--out", point.out, "CSV file (default: standard output)");

  shard::app::FieldsArgs fields;
  auto* fields_cmd = app.add_subcommand("fields", "List the particle fields and the output quantities [output].fields accepts");
  fields_cmd->add_flag("--json", fields.json, "Print the field registry as JSON");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return cli_error(e);
  }

  if (*run_cmd) return shard::app::guarded("run", [&] { return shard::app::run_command(run); });
  if (*check_cmd) return shard::app::guarded("check", [&] { return shard::app::check_command(check); });
  if (*mat_cmd) return shard::app::guarded("materials", [&] { return shard::app::materials_command(materials); });
  if (*keys_cmd) return shard::app::guarded("keys", [&] { return shard::app::keys_command(keys); });
  if (*fields_cmd) return shard::app::guarded("fields", [&] { return shard::app::fields_command(fields); });
  if (*point_cmd) return shard::app::guarded("point", [&] { return shard::app::point_command(point); });
  return exit_input_error;
}
