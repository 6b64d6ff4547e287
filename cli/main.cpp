// fuzzysmc: design, identify, tune and benchmark sliding-mode controllers for servo mechanisms.
#include <glog/logging.h>

#include <exception>
#include <iostream>

#include "commands.hpp"
#include "fsmc/core/errors.hpp"

int main(int argc, char** argv) {
  // Ceres logs through glog to stderr (ERROR and up, whatever its own logging_type), which turned
  // the one line of a failed fit into three; the solver's words reach the user in its summary.
  FLAGS_minloglevel = google::GLOG_FATAL;

  CLI::App app{"fuzzysmc: simulate, identify, tune and benchmark classic and fuzzy sliding-mode "
               "control of servo-driven mechanisms"};
  app.require_subcommand(1);
  fsmc::cli::add_simulate_command(app);
  fsmc::cli::add_tune_command(app);
  fsmc::cli::add_identify_command(app);
  fsmc::cli::add_benchmark_command(app);
  fsmc::cli::add_export_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::ParseError& error) {
    // CLI11 formats subcommand help itself; everything else is a usage error.
    if (error.get_exit_code() == 0) return app.exit(error);
    std::cerr << "fuzzysmc: " << error.what() << " (see --help)\n";
    return 2;
  } catch (const fsmc::InputError& error) {
    std::cerr << "fuzzysmc: " << error.what() << '\n';
    return 2;
  } catch (const fsmc::SimulationDiverged& error) {
    std::cerr << "fuzzysmc: " << error.what() << '\n';
    return 2;
  } catch (const fsmc::SolverFailed& error) {
    std::cerr << "fuzzysmc: " << error.what() << '\n';
    return 3;
  } catch (const fsmc::OutputError& error) {
    std::cerr << "fuzzysmc: " << error.what() << '\n';
    return 1;
  } catch (const std::logic_error& error) {
    // Ours, never the user's: a check inside fuzzysmc that should not fail.
    std::cerr << "fuzzysmc: internal error: " << error.what() << " (please report it)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "fuzzysmc: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
