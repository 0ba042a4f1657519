// crashsweep: the command a user types. Results to stdout, logs and errors to stderr.
#include <iostream>

#include <CLI/CLI.hpp>

#include "criteria_command.hpp"
#include "exit_code.hpp"

int main(int argc, char** argv) {
  using namespace crashsweep::cli;

  CLI::App app{"crashsweep: parametric crash studies of motorcyclists and pedestrians"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "crashsweep 0.1.0");

  // crashsweep criteria FILE.csv
  CriteriaOptions criteria;
  CLI::App* criteria_command = app.add_subcommand(
      "criteria",
      "Injury criteria (peak, 3 ms clip, HIC15/36, skull fracture risk) of a head or "
      "chest acceleration channel in a CSV file with a time column in s and either a "
      "or ax,ay,az");
  criteria_command->add_option("file", criteria.file, "CSV channel file")->required();
  criteria_command->add_option("--units", criteria.units, "unit of the acceleration columns")
      ->check(CLI::IsMember({"g", "m/s2"}))
      ->capture_default_str();
  criteria_command->add_option("--cfc", criteria.cfc, "SAE J211 channel frequency class, or none")
      ->check(CLI::IsMember({"1000", "600", "180", "60", "none"}))
      ->capture_default_str();
  criteria_command->add_option("--format", criteria.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInvalidInput;
  }

  if (criteria_command->parsed()) return run_criteria(criteria, std::cout, std::cerr);
  return kExitInvalidInput;
}
