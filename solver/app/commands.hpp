#pragma once
// The `shard` subcommands (interface.md "Command line"). Each returns the process exit
// status: 0 ok, 2 input error (nothing written), 3 numerical failure, 4 I/O failure.
// main.cpp parses the command line with CLI11 and fills these argument structs.
#include <optional>
#include <string>
#include <vector>

namespace shard::app {

struct RunArgs {
  std::string case_file;
  std::optional<std::string> out;
  std::vector<std::string> sets;
  std::optional<int> threads;
  std::optional<std::string> balance;  // under mpirun: "count" or "cost" (parallel/domain.hpp)
  std::optional<std::string> restart;
  std::optional<std::string> resume;  // RUN_DIR: its case.toml and newest checkpoint
  bool force = false;                 // replace an existing run directory
  bool quiet = false;
};

struct CheckArgs {
  std::string case_file;
  std::vector<std::string> sets;
  std::optional<int> threads;  // for the measured rate
};

struct MaterialsArgs {
  std::optional<std::string> name;
};

struct PointArgs {
  std::string material;
  std::optional<std::string> materials_file;
  std::string path = "uniaxial_strain";
  double strain = 0;
  bool unload = false;
  int steps = 100;
  double rate = 1e3;
  std::string jh2_update = "explicit";
  std::optional<double> temperature;  // initial temperature of a Johnson-Cook point, K
  std::optional<std::string> out;
};

struct KeysArgs {
  std::optional<std::string> table;
  bool markdown = false;
};

struct FieldsArgs {
  bool json = false;
};

int run_command(const RunArgs& a);
int keys_command(const KeysArgs& a);
int check_command(const CheckArgs& a);
int materials_command(const MaterialsArgs& a);
int point_command(const PointArgs& a);
int fields_command(const FieldsArgs& a);

}  // namespace shard::app
