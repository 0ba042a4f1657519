// crashsweep: the command a user types. Results to stdout, logs and errors to stderr.
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include <crashsweep/criteria/colour_band.hpp>
#include <crashsweep/service/dds_config.hpp>

#include "compare_command.hpp"
#include "criteria_command.hpp"
#include "diff_command.hpp"
#include "exit_code.hpp"
#include "export_command.hpp"
#include "parameters_command.hpp"
#include "query_command.hpp"
#include "report_command.hpp"
#include "ride_command.hpp"
#include "sensitivity_command.hpp"
#include "service_commands.hpp"
#include "shell_completion.hpp"
#include "simulate_command.hpp"
#include "store_command.hpp"

namespace {

std::atomic<bool> interrupted{false};

void interrupt(int /*signal*/) { interrupted.store(true); }

// colour only for a person at a terminal who has not asked for none (docs/architecture.md "Command
// line", no-color.org)
bool colour_for(int fd) {
  const char* no_colour = std::getenv("NO_COLOR");
  return isatty(fd) != 0 && (no_colour == nullptr || *no_colour == '\0');
}

// the options every command that talks to the services has
void add_service_options(CLI::App* command, crashsweep::cli::ServiceOptions& options) {
  command->add_option("--domain", options.domain,
                      "DDS domain id of the services (default $CRASHSWEEP_DOMAIN or 0)");
  command
      ->add_option("--timeout-s", options.timeout_s,
                   "how long to wait for a coordinator to answer, s")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  command->add_option("--secret-file", options.secret_file,
                      "the pool's shared secret (mode 600): what is sent is tagged with "
                      "HMAC-SHA256 under it, and answers without its tag are dropped (default "
                      "$CRASHSWEEP_SECRET_FILE; none: the DDS domain is trusted)");
}

std::vector<std::string> band_names() {
  std::vector<std::string> names;
  for (const auto& set : crashsweep::criteria::band_sets()) names.push_back(set.name);
  return names;
}

std::string bands_help() {
  std::string help = "colour bands of the criteria on a terminal:";
  for (const auto& set : crashsweep::criteria::band_sets())
    help += "\n  " + set.name + ": " + set.source;
  return help;
}

}  // namespace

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
  criteria_command->add_option("file", criteria.file, "CSV channel file, or an ISO-MME test (.mme)")
      ->required();
  criteria_command->add_option("--channel", criteria.channel,
                               "ISO-MME: the acceleration channel's code, '?' any character "
                               "(default: the head's x, y, z; the header gives the unit)");
  criteria_command->add_option("--units", criteria.units, "unit of a CSV's acceleration columns")
      ->check(CLI::IsMember({"g", "m/s2"}))
      ->capture_default_str();
  criteria_command->add_option("--cfc", criteria.cfc, "SAE J211 channel frequency class, or none")
      ->check(CLI::IsMember({"1000", "600", "180", "60", "none"}))
      ->capture_default_str();
  criteria_command->add_option("--format", criteria.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  // crashsweep compare SIM REF
  CompareOptions compare;
  CLI::App* compare_command = app.add_subcommand(
      "compare",
      "ISO/TS 18571 rating (corridor, phase, magnitude, slope, overall, grade) of a simulated "
      "channel against a reference, each a CSV channel file or an ISO-MME test");
  compare_command->add_option("simulation", compare.simulation, "the simulation's channel file")
      ->required();
  compare_command->add_option("reference", compare.reference, "the reference's (a test's)")
      ->required();
  compare_command->add_option("--channel", compare.channel,
                              "ISO-MME code ('?' any character) or CSV column, in both");
  compare_command->add_option("--simulation-channel", compare.simulation_channel,
                              "... in the simulation only");
  compare_command->add_option("--reference-channel", compare.reference_channel,
                              "... in the reference only");
  compare_command->add_option("--format", compare.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  // crashsweep export --job J --case K --iso-mme DIR
  ExportOptions export_options;
  CLI::App* export_command = app.add_subcommand(
      "export", "Rerun one stored case and write its channels as ISO-MME (ISO/TS 13499) or CSV");
  export_command->add_option("--store", export_options.store, "SQLite summary store")
      ->capture_default_str();
  export_command->add_option("--job", export_options.job, "job name (default: the latest)");
  export_command->add_option("--case", export_options.case_index, "case number, as query prints it")
      ->required()
      ->check(CLI::NonNegativeNumber);
  export_command->add_option("--iso-mme", export_options.iso_mme_dir,
                             "write an ISO-MME test <job>_<case> here");
  export_command->add_option("--csv", export_options.csv_dir, "write the CSV channel files here");

  // crashsweep store check | backup OUT
  std::filesystem::path store_path = "crashsweep.db";
  std::filesystem::path backup_destination;
  CLI::App* store_command =
      app.add_subcommand("store", "Look after a summary store: check it, back it up");
  store_command->require_subcommand(1);
  CLI::App* store_check = store_command->add_subcommand(
      "check", "SQLite's integrity check and the store's invariants: 0 sound, 1 problems found");
  store_check->add_option("--store", store_path, "SQLite summary store")->capture_default_str();
  CLI::App* store_backup = store_command->add_subcommand(
      "backup",
      "Copy the store to a new file (SQLite online backup: safe while a coordinator "
      "writes it)");
  store_backup->add_option("out", backup_destination, "the copy, a new file")->required();
  store_backup->add_option("--store", store_path, "SQLite summary store")->capture_default_str();

  // crashsweep report --out DIR
  ReportOptions report;
  CLI::App* report_command = app.add_subcommand(
      "report",
      "Write a job's static HTML report: heat maps, the table, and for the chosen cases their "
      "traces, contacts and 3-D replay (rerun in-process and checked against the store)");
  report_command->add_option("--store", report.store, "SQLite summary store")
      ->capture_default_str();
  report_command->add_option("--job", report.job, "job name or id (default: the latest)");
  report_command->add_option("--out", report.out, "folder to write index.html and its files in")
      ->required();
  report_command
      ->add_option("--cases", report.cases,
                   "cases with a page: all, worst:N (by --metric) or numbers 3,7,12")
      ->capture_default_str();
  report_command->add_option("--metric", report.metric, "what the heat map shows first")
      ->capture_default_str();
  report_command->add_option("--bands", report.bands, "colour bands of HIC and peak g")
      ->check(CLI::IsMember({"table-7-1", "fmvss-208", "ece-r22-05", "euro-ncap", "gtr-9"}))
      ->capture_default_str();
  report_command->add_option("--threads", report.threads,
                             "reruns at a time (default: the CPUs this process may use)");

  // crashsweep diff --baseline OLD
  DiffOptions diff;
  CLI::App* diff_command = app.add_subcommand(
      "diff",
      "Compare a job's results with a baseline (a store, or a CSV of query), case by case "
      "matched by parameters: 0 within tolerance, 1 something moved");
  diff_command->add_option("--baseline", diff.baseline, "baseline store (.db) or query CSV")
      ->required();
  diff_command->add_option("--store", diff.store, "the current store")->capture_default_str();
  diff_command->add_option("--job", diff.job, "the job in both (default: the latest of each)");
  diff_command->add_option("--metrics", diff.metrics,
                           "metrics compared, comma-separated (default: all both carry)");
  diff_command->add_option("--rtol", diff.rtol, "relative tolerance")->capture_default_str();
  diff_command->add_option("--atol", diff.atol, "absolute tolerance")->capture_default_str();
  diff_command->add_option("--format", diff.format, "output format")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  diff_command->add_option("--junit", diff.junit, "also a JUnit report here");

  // crashsweep simulate --scenario ...
  SimulateOptions simulate;
  CLI::App* simulate_command =
      app.add_subcommand("simulate", "Run one case in-process on ODE and print its criteria");
  add_simulate_options(*simulate_command, simulate);

  // crashsweep parameters [SCENARIO]
  std::string parameters_scenario;
  bool parameters_markdown = false;
  CLI::App* parameters_command = app.add_subcommand(
      "parameters",
      "The case parameters of each scenario (a job file's keys, simulate's options): default, "
      "range, meaning");
  parameters_command->add_option("scenario", parameters_scenario, "one scenario (default: all)");
  parameters_command->add_flag("--markdown", parameters_markdown, "as Markdown tables");

  // crashsweep ride [--manoeuvre FILE] ...
  RideOptions ride_options;
  CLI::App* ride_command = app.add_subcommand(
      "ride", "The planar ride model of the thesis (chapter 5, appendix A1) through a manoeuvre");
  ride_command->add_option("--manoeuvre", ride_options.manoeuvre,
                           "TOML file of [[phase]] start_s, end_s, acceleration_mps2, front_share "
                           "(default: the thesis's A1.4.1)");
  ride_command->add_option("--duration-s", ride_options.duration_s,
                           "simulated time, s (default 20)");
  ride_command->add_option("--out", ride_options.out_dir,
                           "write ride.csv and the six plots of thesis Figures A2-A7 (SVG) here");
  ride_command->add_option("--method", ride_options.method, "CVODE method")
      ->check(CLI::IsMember({"adams", "bdf"}))
      ->capture_default_str();
  ride_command->add_option("--format", ride_options.format, "output format")
      ->check(CLI::IsMember({"table", "json"}))
      ->capture_default_str();

  // crashsweep run [JOB.toml]
  RunOptions run_options;
  CLI::App* run_command = app.add_subcommand(
      "run",
      "Run a sweep job on this machine: a coordinator and workers as child processes over DDS on "
      "loopback; prints the result table");
  run_command->add_option("job", run_options.job_file,
                          "job file (TOML, docs/architecture.md \"Job files\"); default: "
                          "jobs/thesis-table-7-1.toml, "
                          "built in");
  run_command
      ->add_option("--workers", run_options.workers,
                   "worker processes (default: the number of cores)")
      ->check(CLI::Range(1U, 64U));
  run_command->add_option("--store", run_options.store, "SQLite summary store")
      ->capture_default_str();
  run_command->add_option("--bands", run_options.bands, bands_help())
      ->check(CLI::IsMember(band_names()))
      ->capture_default_str();
  run_command->add_option("--format", run_options.format, "output format")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();
  run_command->add_option("--junit", run_options.junit,
                          "also a JUnit report of the cases here (one testcase each)");
  run_command
      ->add_option("--max-wall-s", run_options.max_wall_s,
                   "cancel the job cleanly past this wall time, s, reporting the unfinished cases")
      ->check(CLI::PositiveNumber);
  run_command->add_flag("--durable", run_options.durable,
                        "the coordinator commits with synchronous=FULL (no commit lost to a power "
                        "loss)");
  run_command
      ->add_option("--max-attempts", run_options.max_attempts,
                   "a case whose worker is lost, or stops naming it, on this many hand-outs ends "
                   "failed")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  run_command
      ->add_option("--max-case-s", run_options.max_case_s,
                   "a case running longer than this many seconds on its worker fails (a job "
                   "file's [limits] case_s wins); 0: no limit")
      ->check(CLI::Range(0.0, 1e9))
      ->capture_default_str();
  add_service_options(run_command, run_options.service);

  // crashsweep submit JOB.toml
  std::filesystem::path submit_file;
  bool submit_wait = false;
  ServiceOptions submit_options;
  CLI::App* submit_command =
      app.add_subcommand("submit", "Submit a sweep job to a running coordinator");
  submit_command->add_option("job", submit_file, "job file (TOML)")->required();
  submit_command->add_flag("--wait", submit_wait, "follow the job until it ends");
  std::filesystem::path submit_junit;
  std::filesystem::path submit_store;
  submit_command->add_option("--junit", submit_junit,
                             "with --wait: a JUnit report of the cases here, from --store");
  submit_command->add_option("--store", submit_store,
                             "the coordinator's store, read for --junit once the job ends");
  add_service_options(submit_command, submit_options);

  // crashsweep status [JOB]
  std::string status_job;
  bool status_watch = false;
  ServiceOptions status_options;
  CLI::App* status_command =
      app.add_subcommand("status", "Progress of the jobs a running coordinator reports");
  status_command->add_option("job", status_job, "job name (default: every job)");
  status_command->add_flag("--watch", status_watch, "follow the job until it ends");
  add_service_options(status_command, status_options);

  // crashsweep cancel JOB
  std::string cancel_job_name;
  ServiceOptions cancel_options;
  CLI::App* cancel_command = app.add_subcommand("cancel", "Cancel a running job");
  cancel_command->add_option("job", cancel_job_name, "job name or id")->required();
  add_service_options(cancel_command, cancel_options);

  // crashsweep query
  QueryOptions query;
  CLI::App* query_command =
      app.add_subcommand("query", "Results of a job from the summary store, as a table");
  query_command->add_option("--store", query.store, "SQLite summary store")->capture_default_str();
  query_command->add_option("--job", query.job, "job name or id (default: the latest)");
  query_command
      ->add_option("--columns", query.columns,
                   "columns: job, case_index, status, message, worker, attempt, cpu_s, "
                   "any parameter, any metric")
      ->delimiter(',');
  query_command->add_option("--where", query.where, "NAME=VALUE filter (repeatable)");
  query_command->add_option("--pivot", query.pivot, "ROW,COL: one metric as a two-way table");
  query_command
      ->add_option("--metric", query.metric,
                   "the pivot's metric; with --stat, one or more (comma-separated)")
      ->capture_default_str();
  query_command
      ->add_option("--group-by", query.group_by,
                   "columns whose values make a group: one row of statistics per group")
      ->delimiter(',');
  query_command
      ->add_option("--stat", query.stats,
                   "statistics of the metric over each group's ok cases: median, mean, sd, n, min, "
                   "max, pNN (default with --group-by: median,p10,p90,n)")
      ->delimiter(',');
  query_command->add_option("--bands", query.bands, bands_help())
      ->check(CLI::IsMember(band_names()))
      ->capture_default_str();
  query_command->add_option("--format", query.format, "output format")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();

  // crashsweep sensitivity
  SensitivityOptions sensitivity;
  CLI::App* sensitivity_command = app.add_subcommand(
      "sensitivity", "What each sampled parameter of a job's [sample] design explains of a metric");
  sensitivity_command->add_option("--store", sensitivity.store, "SQLite summary store")
      ->capture_default_str();
  sensitivity_command->add_option("--job", sensitivity.job, "job name or id (default: the latest)");
  sensitivity_command->add_option("--metric", sensitivity.metric, "the metric explained")
      ->capture_default_str();
  sensitivity_command
      ->add_option("--bootstrap", sensitivity.bootstrap,
                   "resamples for the Sobol indices' 95 % intervals (0: none)")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sensitivity_command->add_option("--format", sensitivity.format, "output format")
      ->check(CLI::IsMember({"table", "csv", "json"}))
      ->capture_default_str();

  // crashsweep completion bash
  std::string shell = "bash";
  CLI::App* completion_command = app.add_subcommand(
      "completion", "Print a shell completion script: source <(crashsweep completion bash)");
  completion_command->add_option("shell", shell, "the shell")
      ->check(CLI::IsMember({"bash"}))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitInvalidInput;
  }

  if (criteria_command->parsed()) return run_criteria(criteria, std::cout, std::cerr);
  if (compare_command->parsed()) return run_compare(compare, std::cout, std::cerr);
  if (diff_command->parsed()) return run_diff(diff, std::cout, std::cerr);
  if (export_command->parsed()) return run_export(export_options, std::cout, std::cerr);
  if (store_check->parsed()) return run_store_check(store_path, std::cout, std::cerr);
  if (store_backup->parsed())
    return run_store_backup(store_path, backup_destination, std::cout, std::cerr);
  if (report_command->parsed()) {
    report.progress = isatty(STDERR_FILENO) != 0;
    return run_report(report, std::cout, std::cerr);
  }
  if (simulate_command->parsed()) return run_simulate(simulate, std::cout, std::cerr);
  if (parameters_command->parsed())
    return run_parameters(parameters_scenario, parameters_markdown, std::cout, std::cerr);
  if (ride_command->parsed()) return run_ride_command(ride_options, std::cout, std::cerr);
  if (sensitivity_command->parsed()) return run_sensitivity(sensitivity, std::cout, std::cerr);
  if (completion_command->parsed()) {
    std::cout << bash_completion(app, "crashsweep");
    return kExitOk;
  }
  if (query_command->parsed()) {
    query.colour = colour_for(STDOUT_FILENO);
    return run_query(query, std::cout, std::cerr);
  }

  // the service commands stop cleanly on Ctrl-C (run stops its children); on one machine they
  // and the services meet on the loopback configuration unless CYCLONEDDS_URI says otherwise
  crashsweep::service::default_to_loopback();
  std::signal(SIGINT, interrupt);
  std::signal(SIGTERM, interrupt);
  const bool progress = isatty(STDERR_FILENO) != 0;
  if (run_command->parsed()) {
    run_options.colour = colour_for(STDOUT_FILENO);
    // a bar on a terminal, a line at every tenth of the job elsewhere (a CI log)
    run_options.service.progress = true;
    return run_job(run_options, interrupted, std::cout, std::cerr);
  }
  if (submit_command->parsed()) {
    submit_options.progress = true;
    return submit_job(submit_file, submit_wait, submit_options, interrupted, std::cout, std::cerr,
                      submit_junit, submit_store);
  }
  if (status_command->parsed()) {
    status_options.progress = progress;
    return job_status(status_job, status_watch, status_options, interrupted, std::cout, std::cerr);
  }
  if (cancel_command->parsed())
    return cancel_job(cancel_job_name, cancel_options, interrupted, std::cout, std::cerr);
  return kExitInvalidInput;
}
