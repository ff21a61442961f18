// Reference DEM: the run loop with its files (time series, summary, VTK, checkpoints) and progress.
// Every file is written to a temporary name and renamed, so an interrupted run never leaves a
// truncated file; the time series of an unfinished run is `timeseries.csv.partial`, and
// `summary.json` exists only once the run has finished.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include "analysis.hpp"
#include "dem.hpp"
#include "vtk.hpp"

namespace dem {
namespace {

const char* const columns =
    "step,time,stage,e,p,q,sx,sy,sz,eps_a,eps_v,breakage,breakage_tension,breakage_compression,breakage_compressed,"
    "zm,zm_bonded,"
    "contacts,intact_bonds,p_bond,q_bond,p_grain,q_grain,sb_xx,sb_yy,sb_zz,sg_xx,sg_yy,sg_zz,unbalanced,dt,"
    "env_time,temperature,pore_pressure,salinity,stable_fraction,breakage_stability,equilibrated,"
    "boundary_work,kinetic_energy,stored_energy,dissipated_sliding,dissipated_rolling,dissipated_twisting,"
    "released_breakage,dissipated_local_damping,environment_energy,energy_residual";
constexpr std::size_t row_fields = sizeof(Row) / sizeof(double);
static_assert(sizeof(Row) == row_fields * sizeof(double), "Row must be doubles only");

std::string csv(const std::vector<Row>& rows) {
  std::string s = std::string(columns) + "\n";
  char buf[32];
  for (const Row& r : rows) {
    const double* v = &r.step;
    for (std::size_t k = 0; k < row_fields; ++k) {
      std::snprintf(buf, sizeof buf, k + 1 < row_fields ? "%.10g," : "%.10g\n", v[k]);
      s += buf;
    }
  }
  return s;
}

std::string clock_text(double seconds) {
  char buf[32];
  const long s = long(seconds + 0.5);
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

}  // namespace

namespace checkpoint_format {
namespace {
struct CrcTable {
  std::uint32_t entry[256];
  constexpr CrcTable() : entry() {
    for (std::uint32_t k = 0; k < 256; ++k) {
      std::uint32_t c = k;
      for (int bit = 0; bit < 8; ++bit) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      entry[k] = c;
    }
  }
};
constexpr CrcTable crc_table{};
}  // namespace

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = ~crc;
  for (std::size_t k = 0; k < size; ++k) c = crc_table.entry[(c ^ p[k]) & 0xffu] ^ (c >> 8);
  return ~c;
}
}  // namespace checkpoint_format

void write_atomically(const std::string& path, const std::string& data) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const char* operation, const std::string& file, int error, int fd) {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw io_error("cannot write '" + path + "': " + operation + " '" + file + "' failed: " + std::strerror(error) +
                   " ('" + path + "' is left as it was)");
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("open", tmp, errno, -1);
  const char* p = data.data();
  std::size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", tmp, errno, fd);
    }
    if (n == 0) fail("write", tmp, EIO, fd);
    p += n;
    left -= std::size_t(n);
  }
  if (::fsync(fd) != 0) fail("fsync", tmp, errno, fd);  // delayed write errors (disk full) show here
  if (::close(fd) != 0) fail("close", tmp, errno, -1);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename to", path, errno, -1);
  // The rename reaches the disk with its directory (best effort: some file systems cannot sync one).
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    (void)::fsync(dfd);
    ::close(dfd);
  }
}

std::string read_file(const std::string& path) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw config_error("cannot read '" + path + "': " + (errno ? std::strerror(errno) : "open failed"));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw config_error("cannot read '" + path + "': read error");
  return s.str();
}

void Simulation::run() {
  std::filesystem::create_directories(cfg_.out);
  progress_clock_ = now();
  progress_step_ = step_;
  while (stage_ != Stage::done && step_ < cfg_.max_steps) {
    const bool loading = stage_ == Stage::load;
    const bool frame = cfg_.vtk_interval > 0 && step_ % cfg_.vtk_interval == 0;  // a measured step
    const double t0 = now(), c0 = cpu_now();
    advance_one();
    const double spent = now() - t0, cpu = cpu_now() - c0;
    wall_seconds_ += spent;
    cpu_seconds_ += cpu;
    if (loading) load_wall_seconds_ += spent, load_cpu_seconds_ += cpu, ++load_steps_timed_;
    if (cfg_.checkpoint_interval > 0 && step_ % cfg_.checkpoint_interval == 0) write_checkpoint();
    if (frame) write_vtk();
    report_progress(false);
  }
  report_progress(true);
  if (stage_ == Stage::done) {
    write_outputs();
  } else {  // stopped by numerics.max_steps: leave a resumable run, not a finished-looking one
    write_checkpoint();
    std::cerr << "thmc_dem: stopped at numerics.max_steps = " << cfg_.max_steps << "; resume with --restart "
              << cfg_.out << "/checkpoint.bin numerics.max_steps=N\n";
  }
}

// A checkpoint that cannot be written stops the run: the error names the file and the reason, and
// says which checkpoint on disk the run can be resumed from (the previous one is never touched).
void Simulation::write_checkpoint() {
  const std::string file = cfg_.out + "/checkpoint.bin";
  try {
    write_atomically(file, checkpoint());
    if (cfg_.contacts) write_atomically(cfg_.out + "/contacts.txt", contacts_text());
    checkpoint_step_ = step_;
    write_atomically(cfg_.out + "/timeseries.csv.partial", csv(rows_));
  } catch (const io_error& e) {
    throw io_error(std::string(e.what()) + "; the run stops at step " + std::to_string(step_) +
                   (checkpoint_step_ >= 0 ? "; '" + file + "' holds step " + std::to_string(checkpoint_step_) +
                                                ": resume with --restart " + file
                                          : "; no checkpoint was written by this run"));
  }
}

void Simulation::write_outputs() {
  const std::string dir = cfg_.out + "/";
  if (cfg_.test == "prepare") write_atomically(dir + "sample.bin", checkpoint());
  if (cfg_.vtk_interval > 0 && step_ % cfg_.vtk_interval != 1) write_vtk();  // the last frame
  write_atomically(dir + "timeseries.csv", csv(rows_));
  std::filesystem::remove(dir + "timeseries.csv.partial");
  write_summary();
}

namespace {

using Json = nlohmann::ordered_json;  // keys stay in the order written

// Summary numbers carry 8 significant digits.
double digits8(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.8g", v);
  return std::strtod(buf, nullptr);
}

// Which of summary.json's test-specific keys a test has: the structural yield of a compression
// (ic, csr), the shear strength of a shear test (ctc, csr), the load of each stress path.
bool compression_test(const std::string& test) { return test == "ic" || test == "csr"; }
bool shear_test(const std::string& test) { return test == "ctc" || test == "csr"; }
constexpr const char* yield_keys[] = {"yield_macro", "yield_micro", "yield_macro_log", "yield_micro_log"};
constexpr const char* shear_keys[] = {"peak_q_Pa", "peak_axial_strain", "residual_q_Pa", "e50_Pa"};

// The metrics of a run (summary.json), from its time series alone; sets (or replaces) the keys of
// its test in j and removes those of other tests.
void set_metrics(Json& j, const std::vector<Row>& rows, const std::string& test, double prepare_stress) {
  std::vector<double> p, e, b, eps, q;
  double e_start = 0, p_start = 0;
  for (const Row& r : rows) {
    if (r.stage != double(int(Stage::load))) continue;
    if (p.empty()) e_start = r.e, p_start = r.p;
    p.push_back(r.p), e.push_back(r.e), b.push_back(r.breakage), eps.push_back(r.eps_a), q.push_back(r.q);
  }
  const Strength s = shear_strength(eps, q);
  // Yield is sought on the loading branch only: up to the largest p' (a CSR sample that fails in
  // shear comes back down the e-p' curve); the first doubling of p' is left out: there the sample
  // leaves the anisotropic 1-D state.
  const bool compression = compression_test(test);
  const std::size_t branch = std::size_t(std::max_element(p.begin(), p.end()) - p.begin()) + 1;
  const bool peaked = branch + 1 < p.size() && p.back() < 0.95 * p[branch - 1];  // p' turned back
  p.resize(std::min(p.size(), branch)), e.resize(p.size()), b.resize(p.size());
  const double p_min = 2 * prepare_stress;
  auto yield = [&](const std::vector<double>& y, double sign, StressAxis axis) {
    const YieldPoint point = compression ? structural_yield(p, y, sign, p_min, axis, peaked) : YieldPoint{};
    if (!point.found) return Json(nullptr);
    return Json{{"stress_Pa", digits8(point.stress)}, {"gradient", digits8(point.gradient)}};
  };
  j["void_ratio_start"] = digits8(e_start);
  j["mean_stress_start_Pa"] = digits8(p_start);
  if (compression) {
    j["yield_macro"] = yield(e, -1, StressAxis::linear);
    j["yield_micro"] = yield(b, +1, StressAxis::linear);
    j["yield_macro_log"] = yield(e, -1, StressAxis::log);
    j["yield_micro_log"] = yield(b, +1, StressAxis::log);
  } else {
    for (const char* key : yield_keys) j.erase(key);
  }
  if (shear_test(test)) {
    j["peak_q_Pa"] = digits8(s.peak);
    j["peak_axial_strain"] = digits8(s.peak_strain);
    j["residual_q_Pa"] = digits8(s.residual);
    j["e50_Pa"] = digits8(s.secant_modulus);
  } else {
    for (const char* key : shear_keys) j.erase(key);
  }
}

}  // namespace

void Simulation::write_summary() const {
  const Row last = current_row();
  const double work = double(load_steps_timed_) * double(size());  // particle-steps of the loading stage
  const double rate = load_wall_seconds_ > 0 ? work / load_wall_seconds_ : 0;
  const double cpu_rate = load_cpu_seconds_ > 0 ? work / load_cpu_seconds_ : 0;
  Json j;
  j["status"] = "complete";
  j["test"] = cfg_.test;
  j["salinity_wt_percent"] = digits8(cfg_.salinity);
  j["normalisation"] = cfg_.normalisation;
  j["hydrate"] = cfg_.hydrate;
  if (cfg_.test == "csr") j["stress_ratio"] = digits8(cfg_.stress_ratio);
  if (cfg_.test == "ctc") j["confining_stress_Pa"] = digits8(cfg_.confining_stress);
  j["prepare_stress_Pa"] = digits8(cfg_.prepare_stress);
  j["particles"] = size();
  j["radius_multiplier"] = digits8(lambda_);
  j["saturation"] = digits8(saturation_);
  j["bonds_initial"] = bonds_.size();
  j["bond_youngs_modulus_Pa"] = digits8(hydrate_.youngs_modulus);
  j["bond_compressive_strength_Pa"] = digits8(hydrate_.compressive_strength);
  j["bond_tensile_strength_Pa"] = digits8(hydrate_.tensile_strength);
  j["stability_distance"] = digits8(hydrate_.stability_distance);
  j["fitted_range_caveats"] = Json::array();
  fitted_range_caveats().for_each([&j](thmc::Caveat c) { j["fitted_range_caveats"].push_back(thmc::to_string(c)); });
  set_metrics(j, rows_, cfg_.test, cfg_.prepare_stress);
  j["void_ratio_end"] = digits8(last.e);
  j["mean_stress_end_Pa"] = digits8(last.p);
  j["axial_strain_end"] = digits8(last.eps_a);
  j["breakage_end"] = digits8(last.breakage);
  j["breakage_tension_end"] = digits8(last.breakage_tension);
  j["breakage_compression_end"] = digits8(last.breakage_compression);
  j["breakage_compressed_end"] = digits8(last.breakage_compressed);
  j["steps"] = step_;
  j["simulated_time_s"] = digits8(time_);
  j["time_step_s"] = digits8(dt_);
  j["wall_time_s"] = digits8(wall_seconds_);
  j["cpu_time_s"] = digits8(cpu_seconds_);
  j["loading_particle_steps_per_s"] = digits8(rate);
  j["loading_particle_steps_per_cpu_s"] = digits8(cpu_rate);
  j["neighbour_rebuilds"] = rebuilds_;
  // The energy budget over the run (J; docs/physics.md section 16), its residual also relative
  // to the boundary work.
  if (cfg_.energy) {
    j["energy_boundary_work_J"] = digits8(last.boundary_work);
    j["energy_dissipated_J"] = digits8(last.dissipated_sliding + last.dissipated_rolling + last.dissipated_twisting +
                                       last.released_breakage + last.dissipated_local_damping);
    j["energy_residual_J"] = digits8(last.energy_residual);
    j["energy_residual_relative"] =
        digits8(last.boundary_work != 0 ? last.energy_residual / std::fabs(last.boundary_work) : 0.0);
  }
  for (const auto& [key, value] : env_summary()) j[key] = digits8(value);  // test = env
  write_atomically(cfg_.out + "/summary.json", j.dump(2) + "\n");
}

void analyse_run(const std::string& dir) {
  // summary.json as written above; the metric keys are recomputed, every other key is kept.
  const std::string summary = dir + "/summary.json";
  Json j;
  std::string test;
  double prepare_stress = 2e5;
  try {
    j = Json::parse(read_file(summary));
    test = j.value("test", test);
    prepare_stress = j.value("prepare_stress_Pa", prepare_stress);
  } catch (const Json::exception& e) {
    throw config_error(summary + ": " + e.what());
  }
  // timeseries.csv: the Row fields in order, after a header line.
  std::vector<Row> rows;
  std::istringstream csv_in(read_file(dir + "/timeseries.csv"));
  std::string line;
  std::getline(csv_in, line);
  if (line != columns) throw config_error(dir + "/timeseries.csv: unexpected columns");
  while (std::getline(csv_in, line)) {
    Row r{};
    double* v = &r.step;
    std::istringstream fields(line);
    std::string f;
    for (std::size_t k = 0; k < row_fields && std::getline(fields, f, ','); ++k) v[k] = std::stod(f);
    rows.push_back(r);
  }
  set_metrics(j, rows, test, prepare_stress);
  write_atomically(summary, j.dump(2) + "\n");
}

void Simulation::write_vtk() const {
  // Written after a measured step (stress share of that step, positions one step later). Two
  // PolyData files per frame over the same points, and a ParaView time series of each.
  const std::string dir = cfg_.out + "/vtk";
  std::filesystem::create_directories(dir);
  const std::size_t n = size();
  vtk::PolyData particles;
  particles.time = time_;
  particles.step = step_;
  particles.points.reserve(3 * n);
  for (const Vec& x : x_) particles.points.insert(particles.points.end(), {x.x, x.y, x.z});
  // Particles: radius, velocity, mean stress share of the last measured step.
  particles.verts.resize(n);
  for (std::size_t k = 0; k < n; ++k) particles.verts[k] = std::int64_t(k);
  vtk::Array radius{"radius", 1, r_, {}}, velocity{"velocity", 3, {}, {}}, stress{"mean_stress", 1, stress_share_, {}};
  for (const Vec& v : v_) velocity.float64.insert(velocity.float64.end(), {v.x, v.y, v.z});
  particles.point_data = {std::move(radius), std::move(velocity), std::move(stress)};
  // Bonds: one line per bond created at hydrate formation; state = Fate code (0 intact, 1 broken in
  // tension, 2 in compression, 3 with no strength: outside the stability field); term = the
  // failure mode's term (eq. 5: 0 normal, 1 shear, 2 rolling, 3 twisting), -1 while intact.
  vtk::PolyData bonds;
  bonds.time = time_;
  bonds.step = step_;
  bonds.points = particles.points;
  vtk::Array state{"state", 1, {}, {}}, term{"term", 1, {}, {}};
  for (const Bond& d : bonds_) {
    bonds.lines.insert(bonds.lines.end(), {std::int64_t(d.i), std::int64_t(d.j)});
    state.int32.push_back(int(d.fate.code));
    term.int32.push_back(d.fate == Fate::intact() ? -1 : int(d.term));
  }
  if (!bonds_.empty()) bonds.cell_data = {std::move(state), std::move(term)};
  char name[64];
  for (const auto& [series, data] : {std::pair{"particles", &particles}, std::pair{"bonds", &bonds}}) {
    std::snprintf(name, sizeof name, "%s_%09lld.vtp", series, static_cast<long long>(step_));
    write_atomically(dir + "/" + name, vtk::polydata_file(*data));
    vtk::update_time_series(cfg_.out + "/" + series + ".pvd", std::string("vtk/") + name, step_, time_);
  }
}

void Simulation::report_progress(bool force) {
  if (cfg_.progress_interval <= 0) return;
  const double t = now();
  if (!force && t - progress_clock_ < cfg_.progress_interval) return;
  const double fraction = progress();
  const double steps_per_s = (step_ - progress_step_) / std::max(1e-9, t - progress_clock_);
  const double rate = (fraction - progress_fraction_) / std::max(1e-9, t - progress_clock_);
  const Row r = current_row();
  static const char* const names[] = {"1-D compression", "consolidation", "loading", "done"};
  char line[320];
  std::snprintf(line, sizeof line,
                "thmc_dem [%s w=%g %s] %-15s %5.1f%%  p'=%.3f MPa q=%.3f MPa e=%.3f B=%.3f  step %lld  "
                "%.0f steps/s (%.2f M particle-steps/s)  ETA %s",
                cfg_.test.c_str(), cfg_.salinity, cfg_.normalisation.c_str(), names[int(stage_)], 100 * fraction,
                r.p / 1e6, r.q / 1e6, r.e, r.breakage, static_cast<long long>(step_), steps_per_s,
                steps_per_s * double(size()) / 1e6,
                stage_ == Stage::load && rate > 0 ? clock_text((1 - fraction) / rate).c_str() : "--");
  std::cerr << line << std::endl;
  progress_clock_ = t;
  progress_step_ = step_;
  progress_fraction_ = fraction;
}

}  // namespace dem
