// thmc_dem: the reference DEM's command line.
//   thmc_dem [--config scene.cfg] [key=value ...]        a new run
//   thmc_dem --restart out/checkpoint.bin [--contacts FILE] [output.*=...]  resume a run
//                                                       bit-identically (contact states from a text)
//   thmc_dem --analyse DIR...                             recompute a finished run's metrics
//   thmc_dem --help                                       the keys, their defaults and units
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "dem.hpp"

// Exit codes: the test finished; stopped by numerics.max_steps before the end of the test (a
// checkpoint to resume from is left); another error (a file that cannot be written, ...); a key or
// value refused; a checkpoint refused (damaged, of another version or layout).
enum ExitCode : int { exit_done = 0, exit_error = 1, exit_bad_configuration = 2, exit_stopped = 3, exit_checkpoint_refused = 4 };

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported with the file's name,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    std::string config_file, restart, contacts;
    std::vector<std::string> assignments;
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::cout << "usage: thmc_dem [--config FILE] [key=value ...]\n"
                     "       thmc_dem --restart CHECKPOINT [--contacts CONTACTS.txt] [output.key=value ...]\n"
                     "       thmc_dem --analyse RUN_DIR ...   (recompute yield and strength from timeseries.csv)\n"
                     "exit status: 0 done, 1 error, 2 bad configuration, 3 stopped at numerics.max_steps, "
                     "4 checkpoint refused\n"
                     "\nkeys (default [unit]):\n"
                  << dem::describe_keys();
        return 0;
      }
      if (a == "--analyse") {  // recompute the metrics of finished runs from their time series
        for (++k; k < argc; ++k) dem::analyse_run(argv[k]);
        return 0;
      }
      if ((a == "--config" || a == "--restart" || a == "--contacts") && k + 1 < argc) {
        (a == "--config" ? config_file : a == "--restart" ? restart : contacts) = argv[++k];
      } else if (a.find('=') != std::string::npos) {
        assignments.push_back(a);
      } else {
        throw dem::config_error("command line: unexpected argument '" + a + "' (see --help)");
      }
    }
    if (!restart.empty()) {
      if (!config_file.empty()) throw dem::config_error("command line: --restart takes its scene from the checkpoint");
      dem::Simulation sim = dem::Simulation::resume(restart, assignments);
      if (!contacts.empty()) sim.load_contacts(dem::read_file(contacts), contacts);  // output.contacts writes one
      sim.run();
      return sim.stage() == dem::Stage::done ? exit_done : exit_stopped;
    }
    if (!contacts.empty()) throw dem::config_error("command line: --contacts goes with --restart");
    dem::Config cfg;
    if (!config_file.empty()) dem::apply_text(cfg, dem::read_file(config_file), config_file);
    for (const std::string& a : assignments) dem::apply_assignment(cfg, a, "command line");
    dem::Simulation sim(cfg);
    sim.run();
    return sim.stage() == dem::Stage::done ? exit_done : exit_stopped;
  } catch (const dem::checkpoint_error& e) {
    std::cerr << "thmc_dem: " << e.what() << "\n";
    return exit_checkpoint_refused;
  } catch (const dem::config_error& e) {
    std::cerr << "thmc_dem: " << e.what() << "\n";
    return exit_bad_configuration;
  } catch (const std::exception& e) {
    std::cerr << "thmc_dem: error: " << e.what() << "\n";
    return exit_error;
  }
}
