// Reference DEM: the run loop with its files (time series, summary, VTK, checkpoints) and progress.
// Every file is written to a temporary name and renamed, so an interrupted run never leaves a
// truncated file; the time series of an unfinished run is `timeseries.csv.partial`, and
// `summary.json` exists only once the run has finished.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "analysis.hpp"
#include "dem.hpp"

namespace dem {
namespace {

const char* const columns =
    "step,time,stage,e,p,q,sx,sy,sz,eps_a,eps_v,breakage,breakage_tension,breakage_compression,breakage_compressed,"
    "zm,zm_bonded,"
    "contacts,intact_bonds,p_bond,q_bond,p_grain,q_grain,sb_xx,sb_yy,sb_zz,sg_xx,sg_yy,sg_zz,unbalanced,dt";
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

void write_atomically(const std::string& path, const std::string& data) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(data.data(), std::streamsize(data.size()));
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw config_error("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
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
    if (cfg_.checkpoint_interval > 0 && step_ % cfg_.checkpoint_interval == 0) write_outputs(false);
    if (frame) write_vtk();
    report_progress(false);
  }
  report_progress(true);
  if (stage_ == Stage::done) {
    write_outputs(true);
  } else {  // stopped by numerics.max_steps: leave a resumable run, not a finished-looking one
    write_outputs(false);
    std::cerr << "thmc_dem: stopped at numerics.max_steps = " << cfg_.max_steps << "; resume with --restart "
              << cfg_.out << "/checkpoint.bin numerics.max_steps=N\n";
  }
}

void Simulation::write_outputs(bool final) {
  const std::string dir = cfg_.out + "/";
  if (!final) {
    write_atomically(dir + "checkpoint.bin", checkpoint());
    write_atomically(dir + "timeseries.csv.partial", csv(rows_));
    return;
  }
  if (cfg_.test == "prepare") write_atomically(dir + "sample.bin", checkpoint());
  if (cfg_.vtk_interval > 0 && step_ % cfg_.vtk_interval != 1) write_vtk();  // the last frame
  write_atomically(dir + "timeseries.csv", csv(rows_));
  std::filesystem::remove(dir + "timeseries.csv.partial");
  write_summary();
}

namespace {

// The metrics of a run (summary.json), from its time series alone.
std::string metric_lines(const std::vector<Row>& rows, const std::string& test, double prepare_stress) {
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
  const bool compression = test == "ic" || test == "csr";
  const std::size_t branch = std::size_t(std::max_element(p.begin(), p.end()) - p.begin()) + 1;
  const bool peaked = branch + 1 < p.size() && p.back() < 0.95 * p[branch - 1];  // p' turned back
  p.resize(std::min(p.size(), branch)), e.resize(p.size()), b.resize(p.size());
  const double p_min = 2 * prepare_stress;
  auto yield = [&](const char* name, const std::vector<double>& y, double sign, StressAxis axis) {
    const YieldPoint point = compression ? structural_yield(p, y, sign, p_min, axis, peaked) : YieldPoint{};
    std::ostringstream o;
    o.precision(8);
    o << "  \"" << name << "\": ";
    if (point.found) o << "{\"stress_Pa\": " << point.stress << ", \"gradient\": " << point.gradient << "}";
    else o << "null";
    return o.str() + ",\n";
  };
  std::ostringstream j;
  j.precision(8);
  j << "  \"void_ratio_start\": " << e_start << ",\n"
    << "  \"mean_stress_start_Pa\": " << p_start << ",\n"
    << yield("yield_macro", e, -1, StressAxis::linear) << yield("yield_micro", b, +1, StressAxis::linear)
    << yield("yield_macro_log", e, -1, StressAxis::log) << yield("yield_micro_log", b, +1, StressAxis::log)
    << "  \"peak_q_Pa\": " << s.peak << ",\n"
    << "  \"peak_axial_strain\": " << s.peak_strain << ",\n"
    << "  \"residual_q_Pa\": " << s.residual << ",\n"
    << "  \"e50_Pa\": " << s.secant_modulus << ",\n";
  return j.str();
}

}  // namespace

void Simulation::write_summary() const {
  const Row last = current_row();
  const double work = double(load_steps_timed_) * double(size());  // particle-steps of the loading stage
  const double rate = load_wall_seconds_ > 0 ? work / load_wall_seconds_ : 0;
  const double cpu_rate = load_cpu_seconds_ > 0 ? work / load_cpu_seconds_ : 0;
  std::ostringstream j;
  j.precision(8);
  j << "{\n"
    << "  \"status\": \"complete\",\n"
    << "  \"test\": \"" << cfg_.test << "\",\n"
    << "  \"salinity_wt_percent\": " << cfg_.salinity << ",\n"
    << "  \"normalisation\": \"" << cfg_.normalisation << "\",\n"
    << "  \"hydrate\": " << (cfg_.hydrate ? "true" : "false") << ",\n"
    << "  \"stress_ratio\": " << cfg_.stress_ratio << ",\n"
    << "  \"confining_stress_Pa\": " << cfg_.confining_stress << ",\n"
    << "  \"prepare_stress_Pa\": " << cfg_.prepare_stress << ",\n"
    << "  \"particles\": " << size() << ",\n"
    << "  \"radius_multiplier\": " << lambda_ << ",\n"
    << "  \"saturation\": " << saturation_ << ",\n"
    << "  \"bonds_initial\": " << bonds_.size() << ",\n"
    << "  \"bond_youngs_modulus_Pa\": " << hydrate_.youngs_modulus << ",\n"
    << "  \"bond_compressive_strength_Pa\": " << hydrate_.compressive_strength << ",\n"
    << "  \"bond_tensile_strength_Pa\": " << hydrate_.tensile_strength << ",\n"
    << "  \"stability_distance\": " << hydrate_.stability_distance << ",\n"
    << metric_lines(rows_, cfg_.test, cfg_.prepare_stress)
    << "  \"void_ratio_end\": " << last.e << ",\n"
    << "  \"mean_stress_end_Pa\": " << last.p << ",\n"
    << "  \"axial_strain_end\": " << last.eps_a << ",\n"
    << "  \"breakage_end\": " << last.breakage << ",\n"
    << "  \"breakage_tension_end\": " << last.breakage_tension << ",\n"
    << "  \"breakage_compression_end\": " << last.breakage_compression << ",\n"
    << "  \"breakage_compressed_end\": " << last.breakage_compressed << ",\n"
    << "  \"steps\": " << step_ << ",\n"
    << "  \"simulated_time_s\": " << time_ << ",\n"
    << "  \"time_step_s\": " << dt_ << ",\n"
    << "  \"wall_time_s\": " << wall_seconds_ << ",\n"
    << "  \"cpu_time_s\": " << cpu_seconds_ << ",\n"
    << "  \"loading_particle_steps_per_s\": " << rate << ",\n"
    << "  \"loading_particle_steps_per_cpu_s\": " << cpu_rate << ",\n"
    << "  \"neighbour_rebuilds\": " << rebuilds_ << "\n"
    << "}\n";
  write_atomically(cfg_.out + "/summary.json", j.str());
}

void analyse_run(const std::string& dir) {
  // summary.json: one "key": value per line (as written above); the metric lines are recomputed.
  std::vector<std::pair<std::string, std::string>> entries;
  std::istringstream in(read_file(dir + "/summary.json"));
  for (std::string line; std::getline(in, line);) {
    const auto q1 = line.find('"'), q2 = line.find('"', q1 + 1), colon = line.find(':', q2);
    if (q1 == std::string::npos || q2 == std::string::npos || colon == std::string::npos) continue;
    std::string value = line.substr(colon + 1);
    while (!value.empty() && (value.back() == ',' || value.back() == ' ')) value.pop_back();
    entries.emplace_back(line.substr(q1 + 1, q2 - q1 - 1), value);
  }
  auto get = [&](const std::string& key, const std::string& fallback) {
    for (const auto& e : entries)
      if (e.first == key) return e.second;
    return fallback;
  };
  std::string test = get("test", "\"\"");
  test = test.substr(test.find('"') + 1, test.rfind('"') - test.find('"') - 1);
  const double prepare_stress = std::stod(get("prepare_stress_Pa", "2e5"));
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
  std::istringstream fresh(metric_lines(rows, test, prepare_stress));
  for (std::string m; std::getline(fresh, m);) {
    const auto q1 = m.find('"'), q2 = m.find('"', q1 + 1), colon = m.find(':', q2);
    const std::string key = m.substr(q1 + 1, q2 - q1 - 1);
    std::string value = m.substr(colon + 1);
    while (!value.empty() && (value.back() == ',' || value.back() == ' ')) value.pop_back();
    bool replaced = false;
    for (auto& e : entries)
      if (e.first == key) e.second = value, replaced = true;
    if (!replaced) entries.emplace_back(key, value);
  }
  std::string out = "{\n";
  for (std::size_t k = 0; k < entries.size(); ++k)
    out += "  \"" + entries[k].first + "\":" + entries[k].second + (k + 1 < entries.size() ? ",\n" : "\n");
  write_atomically(dir + "/summary.json", out + "}\n");
}

void Simulation::write_vtk() const {
  // Written after a measured step (stress share of that step, positions one step later).
  const std::string dir = cfg_.out + "/vtk";
  std::filesystem::create_directories(dir);
  const std::size_t n = size();
  std::ostringstream pts;
  pts.precision(9);
  pts << "POINTS " << n << " double\n";
  for (const Vec& x : x_) pts << x.x << ' ' << x.y << ' ' << x.z << '\n';
  // Particles: radius, velocity, mean stress share of the last measured step.
  std::ostringstream o;
  o.precision(9);
  o << "# vtk DataFile Version 3.0\nthmc reference DEM particles, step " << step_ << "\nASCII\nDATASET POLYDATA\n"
    << pts.str() << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t k = 0; k < n; ++k) o << "1 " << k << '\n';
  o << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (double r : r_) o << r << '\n';
  o << "VECTORS velocity double\n";
  for (const Vec& v : v_) o << v.x << ' ' << v.y << ' ' << v.z << '\n';
  o << "SCALARS mean_stress double 1\nLOOKUP_TABLE default\n";
  for (double s : stress_share_) o << s << '\n';
  char name[64];
  std::snprintf(name, sizeof name, "/particles_%09lld.vtk", static_cast<long long>(step_));
  write_atomically(dir + name, o.str());
  // Bonds: one line per bond created at hydrate formation; state 0 intact, 1 broken in tension,
  // 2 broken in compression; term = dominant term of eq. 5 (0 normal, 1 shear, 2 rolling, 3 twisting).
  std::ostringstream b;
  b << "# vtk DataFile Version 3.0\nthmc reference DEM bonds, step " << step_ << "\nASCII\nDATASET POLYDATA\n"
    << pts.str() << "LINES " << bonds_.size() << ' ' << 3 * bonds_.size() << '\n';
  for (const Bond& d : bonds_) b << "2 " << d.i << ' ' << d.j << '\n';
  b << "CELL_DATA " << bonds_.size() << "\nSCALARS state int 1\nLOOKUP_TABLE default\n";
  for (const Bond& d : bonds_) b << int(d.fate) << '\n';
  b << "SCALARS term int 1\nLOOKUP_TABLE default\n";
  for (const Bond& d : bonds_) b << (d.fate == Fate::intact ? -1 : int(d.term)) << '\n';
  std::snprintf(name, sizeof name, "/bonds_%09lld.vtk", static_cast<long long>(step_));
  write_atomically(dir + name, b.str());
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
