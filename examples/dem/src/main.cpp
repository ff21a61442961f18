// thmc_dem: the reference DEM's command line.
//   thmc_dem [--config scene.cfg] [key=value ...]        a new run
//   thmc_dem --restart out/checkpoint.bin [output.*=...]  resume a run bit-identically
//   thmc_dem --analyse DIR...                             recompute a finished run's metrics
//   thmc_dem --help                                       the keys, their defaults and units
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "dem.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported with the file's name,
  // instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    std::string config_file, restart;
    std::vector<std::string> assignments;
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::cout << "usage: thmc_dem [--config FILE] [key=value ...]\n"
                     "       thmc_dem --restart CHECKPOINT [output.key=value ...]\n"
                     "       thmc_dem --analyse RUN_DIR ...   (recompute yield and strength from timeseries.csv)\n"
                     "\nkeys (default [unit]):\n"
                  << dem::describe_keys();
        return 0;
      }
      if (a == "--analyse") {  // recompute the metrics of finished runs from their time series
        for (++k; k < argc; ++k) dem::analyse_run(argv[k]);
        return 0;
      }
      if ((a == "--config" || a == "--restart") && k + 1 < argc) {
        (a == "--config" ? config_file : restart) = argv[++k];
      } else if (a.find('=') != std::string::npos) {
        assignments.push_back(a);
      } else {
        throw dem::config_error("command line: unexpected argument '" + a + "' (see --help)");
      }
    }
    if (!restart.empty()) {
      if (!config_file.empty()) throw dem::config_error("command line: --restart takes its scene from the checkpoint");
      dem::Simulation sim = dem::Simulation::resume(restart, assignments);
      sim.run();
      return 0;
    }
    dem::Config cfg;
    if (!config_file.empty()) dem::apply_text(cfg, dem::read_file(config_file), config_file);
    for (const std::string& a : assignments) dem::apply_assignment(cfg, a, "command line");
    dem::Simulation sim(cfg);
    sim.run();
    return 0;
  } catch (const dem::config_error& e) {
    std::cerr << "thmc_dem: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "thmc_dem: error: " << e.what() << "\n";
    return 1;
  }
}
