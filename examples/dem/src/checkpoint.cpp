// Reference DEM: checkpoints (the format, writing, reading and checking them; resuming a run and
// loading a prepared sample from one) and the contacts' states as portable text.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>
#include <type_traits>

#include <thmc/state_text.hpp>

#include "dem.hpp"

namespace dem {
namespace {

// Checkpoint archives: one field list (Simulation::serialise_*) drives both directions. Records
// with padding (the contact state, Contact, Bond, Axis, HydrateProperties) go field by field, the
// contact state by its descriptors, so that equal states give equal bytes; plain arrays of numbers
// go as bytes.
template <class A> void visit_record(A& a, State& s) {
  thmc::for_each_field(s, [&](const thmc::FieldInfo&, auto& v) { a(v); });
}
static_assert(sizeof(Contact) == 4 * sizeof(std::uint32_t) + sizeof(State), "a Contact field is not serialised");
template <class A> void visit_record(A& a, Contact& c) {
  a(c.i), a(c.j), a(c.bond), a(c.active);
  visit_record(a, c.state);
}
static_assert(sizeof(Bond) == 4 * sizeof(double), "a Bond field is not serialised");
template <class A> void visit_record(A& a, Bond& b) { a(b.i), a(b.j), a(b.fate), a(b.term), a(b.step), a(b.normal_force); }
static_assert(sizeof(Axis) == 10 * sizeof(double), "an Axis field is not serialised");
template <class A> void visit_record(A& a, Axis& x) {
  a(x.lo), a(x.hi), a(x.mode), a(x.target), a(x.max_strain_rate), a(x.speed);
  a(x.force_lo), a(x.force_hi), a(x.stiffness_lo), a(x.stiffness_hi);
}
static_assert(sizeof(thmc::HydrateProperties<double>) == 5 * sizeof(double), "a HydrateProperties field is not serialised");
template <class A> void visit_record(A& a, thmc::HydrateProperties<double>& h) {
  a(h.youngs_modulus), a(h.compressive_strength), a(h.tensile_strength), a(h.stability_distance), a(h.zone);
}
template <class T, class = void> struct is_record : std::false_type {};
template <class T>
struct is_record<T, std::void_t<decltype(visit_record(std::declval<int&>(), std::declval<T&>()))>> : std::true_type {};

struct Writer {
  std::string bytes;
  template <class T> void operator()(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    if constexpr (std::is_array_v<T>) {
      for (const auto& e : v) (*this)(e);
    } else if constexpr (is_record<T>::value) {
      visit_record(*this, const_cast<T&>(v));  // only read
    } else {
      bytes.append(reinterpret_cast<const char*>(&v), sizeof(T));
    }
  }
  template <class T> void operator()(const std::vector<T>& v) {
    (*this)(std::uint64_t(v.size()));
    if constexpr (is_record<T>::value) {
      for (const T& e : v) (*this)(e);
    } else if (!v.empty()) {
      bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
    }
  }
};
// The bytes of one record as Writer writes it.
template <class T> std::size_t wire_size() {
  Writer w;
  w(T{});
  return w.bytes.size();
}

// Reads a payload whose checksum has been verified: running out of bytes means the writer and this
// build disagree on the layout (the layout fingerprints should have said so first).
struct Reader {
  const std::string& bytes;
  std::size_t at;
  const std::string& source;
  void take(void* out, std::size_t n) {
    if (bytes.size() - at < n)
      throw checkpoint_error("checkpoint '" + source + "': payload ends at byte " + std::to_string(bytes.size()) +
                             " inside a record (written by another version of thmc_dem?)");
    if (n > 0) std::memcpy(out, bytes.data() + at, n);  // an empty vector's data() may be null
    at += n;
  }
  template <class T> void operator()(T& v) {
    if constexpr (std::is_array_v<T>) {
      for (auto& e : v) (*this)(e);
    } else if constexpr (is_record<T>::value) {
      visit_record(*this, v);
    } else {
      take(&v, sizeof(T));
    }
  }
  template <class T> void operator()(std::vector<T>& v) {
    std::uint64_t n = 0;
    (*this)(n);
    const std::size_t record = is_record<T>::value ? wire_size<T>() : sizeof(T);
    if (n > (bytes.size() - at) / record)
      throw checkpoint_error("checkpoint '" + source + "': a list of " + std::to_string(n) + " records of " +
                             std::to_string(record) + " bytes runs past the end of the payload");
    v.resize(std::size_t(n));
    if constexpr (is_record<T>::value) {
      for (T& e : v) (*this)(e);
    } else {
      take(v.data(), std::size_t(n) * sizeof(T));
    }
  }
};

namespace fmt = checkpoint_format;

template <class T> void put(std::string& b, std::size_t at, T v) { std::memcpy(&b[at], &v, sizeof v); }
template <class T> T get(const std::string& b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string version_text(std::uint32_t v) {
  return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." + std::to_string(v % 100);
}

constexpr std::uint32_t library_version = THMC_VERSION_MAJOR * 10000 + THMC_VERSION_MINOR * 100 + THMC_VERSION_PATCH;

// Sizes and alignments of every other record the checkpoint stores as bytes, and the parameter
// structs' fields by name and place (from the library's parameter tables).
std::uint64_t record_layout() {
  thmc::Fnv1a64 h;
  auto record = [&](const char* name, std::size_t size, std::size_t align) {
    h.add(name);
    h.add(size);
    h.add(align);
  };
#define THMC_DEM_RECORD(T) record(#T, sizeof(T), alignof(T))
  THMC_DEM_RECORD(thmc::ContactParameters<double>);
  THMC_DEM_RECORD(Vec);
  THMC_DEM_RECORD(Contact);
  THMC_DEM_RECORD(Bond);
  THMC_DEM_RECORD(Axis);
  THMC_DEM_RECORD(Stage);
  THMC_DEM_RECORD(thmc::BreakageCounts);
  THMC_DEM_RECORD(thmc::HydrateProperties<double>);
  THMC_DEM_RECORD(Measure);
  THMC_DEM_RECORD(Row);
  THMC_DEM_RECORD(EnvironmentState);
  THMC_DEM_RECORD(EnergyBudget);
#if THMC_DEM_DISSOCIATION
  record("dissociation: per-bond properties kept outside the field", 1, 1);
#endif
#undef THMC_DEM_RECORD
  const thmc::ContactParameters<double> p{};
  const auto* base = reinterpret_cast<const char*>(&p);
  for (const auto& e : thmc::parameter_table<thmc::ParticleParameters<double>>()) {
    h.add(e.name);
    h.add(std::uint64_t(reinterpret_cast<const char*>(&(p.particle.*e.member)) - base));
  }
  for (const auto& e : thmc::parameter_table<thmc::BondParameters<double>>()) {
    h.add(e.name);
    h.add(std::uint64_t(reinterpret_cast<const char*>(&(p.bond.*e.member)) - base));
  }
  return h.value;
}

// Checks the header and the payload's checksum; returns the payload size. The order of the checks
// makes the message say the first thing that is wrong: not a checkpoint, another format version,
// a truncated or damaged header, another data layout, a truncated or damaged payload.
std::size_t check_checkpoint(const std::string& b, const std::string& source) {
  const std::string file = "checkpoint '" + source + "': ";
  const std::size_t n = b.size();
  auto fail = [&](const std::string& what) { throw checkpoint_error(file + what); };
  const std::size_t prefix = std::min<std::size_t>(n, 7);
  if (std::memcmp(b.data(), fmt::magic, prefix) != 0) fail("not a thmc_dem checkpoint (bad magic)");
  if (n < 8) fail("truncated: " + std::to_string(n) + " bytes, shorter than the " + std::to_string(fmt::header_size) + "-byte header");
  const char v = b[7];
  if (v < '1' || v > '9') fail("not a thmc_dem checkpoint (bad magic)");
  if (v != fmt::magic[7])
    fail("checkpoint format version " + std::string(1, v) + ", expected " + std::to_string(fmt::version) +
         " (written by another version of thmc_dem)");
  if (n < fmt::header_size)
    fail("truncated: " + std::to_string(n) + " bytes, shorter than the " + std::to_string(fmt::header_size) + "-byte header");
  if (get<std::uint32_t>(b, fmt::byte_order_at) == 0x04030201u)  // the mark with its bytes swapped
    fail("written on a machine of the other byte order");
  const std::uint32_t header_crc = fmt::crc32(b.data(), fmt::header_crc_at);
  if (get<std::uint32_t>(b, fmt::header_crc_at) != header_crc)
    fail("header checksum mismatch (stored " + hex(get<std::uint32_t>(b, fmt::header_crc_at)) + ", computed " +
         hex(header_crc) + "): the file is damaged");
  if (get<std::uint32_t>(b, fmt::byte_order_at) != fmt::byte_order_mark) fail("byte-order mark damaged");
  if (get<std::uint32_t>(b, fmt::header_size_at) != fmt::header_size)
    fail("header of " + std::to_string(get<std::uint32_t>(b, fmt::header_size_at)) + " bytes, expected " +
         std::to_string(fmt::header_size));
  const std::uint32_t their_version = get<std::uint32_t>(b, fmt::library_version_at);
  const std::string versions =
      " (written with thmc " + version_text(their_version) + ", this is thmc " + version_text(library_version) + ")";
  const std::uint32_t state_size = get<std::uint32_t>(b, fmt::state_size_at);
  if (state_size != sizeof(State))
    fail("contact state of " + std::to_string(state_size) + " bytes, this build's has " + std::to_string(sizeof(State)) +
         versions + ": the checkpoint cannot be continued by this build");
  const std::uint64_t state_layout = get<std::uint64_t>(b, fmt::state_layout_at);
  if (state_layout != thmc::state_layout_fingerprint<State>())
    fail("contact-state layout " + hex(state_layout) + " differs from this build's " + hex(thmc::state_layout_fingerprint<State>()) +
         " (fields added, renamed, retyped or moved)" + versions + ": the checkpoint cannot be continued by this build");
  const std::uint64_t records = get<std::uint64_t>(b, fmt::record_layout_at);
  if (records != record_layout())
    fail("record layout " + hex(records) + " differs from this build's " + hex(record_layout()) + versions +
         ": the checkpoint cannot be continued by this build");
  const std::uint64_t payload = get<std::uint64_t>(b, fmt::payload_size_at);
  const std::size_t have = n - fmt::header_size;
  if (have < payload)
    fail("truncated: " + std::to_string(n) + " bytes, the header announces " + std::to_string(fmt::header_size) +
         " + " + std::to_string(payload));
  if (have > payload)
    fail(std::to_string(have - payload) + " bytes after the end of the payload the header announces (" +
         std::to_string(fmt::header_size) + " + " + std::to_string(payload) + ")");
  const std::uint32_t crc = fmt::crc32(b.data() + fmt::header_size, std::size_t(payload));
  if (crc != get<std::uint32_t>(b, fmt::payload_crc_at))
    fail("checksum mismatch (stored " + hex(get<std::uint32_t>(b, fmt::payload_crc_at)) + ", computed " + hex(crc) +
         "): the file is damaged");
  return std::size_t(payload);
}

}  // namespace

// ---- resuming, samples, contact states ----

Simulation Simulation::resume(const std::string& file, const std::vector<std::string>& overrides) {
  const std::string bytes = read_file(file);
  Simulation s(Config{}, NoSample{});
  s.restore(bytes, file);
  for (const std::string& o : overrides) {
    const std::string key = o.substr(0, o.find('='));
    const std::string k = key.substr(0, key.find_last_not_of(" \t") + 1);
    if (k.rfind("output.", 0) != 0 && k != "numerics.max_steps" && k != "numerics.kernel")
      throw config_error("command line: key '" + k +
                         "' cannot change when a run resumes (only output.*, numerics.max_steps and numerics.kernel)");
    apply_assignment(s.cfg_, o, "command line");
  }
  return s;
}

std::string Simulation::contacts_text() const {
  std::vector<thmc::ContactRecord<State>> records;
  records.reserve(contacts_.size());
  for (const Contact& c : contacts_) records.push_back({c.i, c.j, c.state});
  std::ostringstream out;
  thmc::write_states(out, records, Composition::name);
  return out.str();
}

void Simulation::load_contacts(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::vector<thmc::ContactRecord<State>> records;
  try {
    records = thmc::read_states<State>(in, source, Composition::name);
  } catch (const thmc::invalid_argument& e) {
    throw config_error(e.what());
  }
  std::map<std::pair<std::int64_t, std::int64_t>, std::size_t> at;  // (i, j), i < j -> contact
  for (std::size_t c = 0; c < contacts_.size(); ++c) at[{contacts_[c].i, contacts_[c].j}] = c;
  std::vector<const State*> given(contacts_.size(), nullptr);
  std::vector<State> mirrored;  // the states given from the higher index, seen from the lower
  mirrored.reserve(records.size());
  for (const auto& r : records) {
    const bool swapped = r.id_i > r.id_j;  // the state seen from the other particle
    const auto key = swapped ? std::make_pair(r.id_j, r.id_i) : std::make_pair(r.id_i, r.id_j);
    const auto found = at.find(key);
    if (found == at.end())
      throw config_error(source + ": particles " + std::to_string(r.id_i) + " and " + std::to_string(r.id_j) +
                         " are not a listed contact of this run");
    if (given[found->second])
      throw config_error(source + ": the contact of particles " + std::to_string(key.first) + " and " +
                         std::to_string(key.second) + " is given twice");
    given[found->second] = swapped ? &mirrored.emplace_back(thmc::mirrored(r.state)) : &r.state;
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c)
    if (!given[c])
      throw config_error(source + ": no state for the listed contact of particles " + std::to_string(contacts_[c].i) +
                         " and " + std::to_string(contacts_[c].j));
  // Every state checked: only now does this simulation change.
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    Contact& c = contacts_[k];
    c.state = *given[k];
    // A bond the text gives to a pair that had none here (states from another host): it gets an
    // intact record, so that its breakage is counted and its fate kept like any other bond's.
    if (Model::bonded(c.state) && c.bond < 0) {
      c.bond = std::int32_t(bonds_.size());
      bonds_.push_back(Bond{c.i, c.j, Fate::intact(), thmc::FailureTerm{}, -1, 0.0});
    }
  }
}

void Simulation::load_sample(std::string file) {  // a copy: restore() replaces cfg_
  const Config wanted = cfg_;
  const thmc::CaveatLog met = caveats_;  // this run's, not the preparation's
  restore(read_file(file), file);
  if (stage_ != Stage::done || cfg_.test != "prepare")
    throw config_error("config: key 'sample.file' = '" + file + "': not a prepared sample (run test=prepare)");
  for (const std::string& k : sample_keys())
    if (value_of(cfg_, k) != value_of(wanted, k))
      throw config_error("config: key '" + k + "' = " + value_of(wanted, k) + " differs from the sample file's " +
                         value_of(cfg_, k) + " (sample.file = " + file + ")");
  cfg_ = wanted;
  rows_.clear();
  wall_seconds_ = cpu_seconds_ = load_wall_seconds_ = load_cpu_seconds_ = 0;  // this run's time only
  load_steps_timed_ = 0;
  caveats_ = met;
  after_preparation();
}

// ---- checkpoint ----

template <class Archive>
void Simulation::serialise_state(Archive& a) {
  a(params_);
  a(x_), a(v_), a(w_), a(f_), a(t_), a(x_ref_), a(r_), a(stress_share_);
  a(contacts_), a(bonds_), a(axes_), a(stage_);
  a(step_), a(rebuilds_), a(breakage_);
  a(time_), a(dt_), a(max_disp2_), a(lambda_), a(saturation_), a(hydrate_);
  a(ramp_from_), a(ramp_to_), a(ramp_start_), a(ref_height_), a(ref_volume_);
  a(stage_start_time_), a(stage_start_step_), a(measure_), a(rows_), a(env_), a(energy_), a(fw_);
#if THMC_DEM_DISSOCIATION
  a(env_kept_);
#endif
}

template <class Archive>
void Simulation::serialise_timers(Archive& a) {  // for the summary only
  a(wall_seconds_), a(cpu_seconds_), a(load_wall_seconds_), a(load_cpu_seconds_), a(load_steps_timed_);
  // The fitted-range caveats met so far: a resumed run's summary.json lists them too, and their
  // warnings are not printed again.
  std::uint32_t caveat_bits = caveats_.seen().bits();
  a(caveat_bits);
  if constexpr (std::is_same_v<Archive, Reader>) {
    caveats_ = thmc::CaveatLog{};
    caveats_.first_seen(thmc::Caveats::from_bits(caveat_bits));
  }
}

std::string Simulation::state_bytes() const {
  Writer w;
  const_cast<Simulation*>(this)->serialise_state(w);  // serialise_* only read through a Writer
  return w.bytes;
}

std::string Simulation::checkpoint() const {
  Writer w;
  w.bytes.assign(fmt::header_size, '\0');
  const std::string text = to_text(cfg_);
  w(std::uint64_t(text.size()));
  w.bytes += text;
  const_cast<Simulation*>(this)->serialise_state(w);
  const_cast<Simulation*>(this)->serialise_timers(w);
  std::string& b = w.bytes;
  std::memcpy(&b[fmt::magic_at], fmt::magic, sizeof fmt::magic);
  put<std::uint32_t>(b, fmt::header_size_at, fmt::header_size);
  put<std::uint32_t>(b, fmt::byte_order_at, fmt::byte_order_mark);
  put<std::uint64_t>(b, fmt::payload_size_at, b.size() - fmt::header_size);
  put<std::uint32_t>(b, fmt::payload_crc_at, fmt::crc32(b.data() + fmt::header_size, b.size() - fmt::header_size));
  put<std::uint32_t>(b, fmt::state_size_at, sizeof(State));
  put<std::uint64_t>(b, fmt::state_layout_at, thmc::state_layout_fingerprint<State>());
  put<std::uint64_t>(b, fmt::record_layout_at, record_layout());
  put<std::uint32_t>(b, fmt::library_version_at, library_version);
  put<std::uint32_t>(b, fmt::header_crc_at, fmt::crc32(b.data(), fmt::header_crc_at));
  return b;
}

void Simulation::restore(const std::string& bytes, const std::string& source) {
  check_checkpoint(bytes, source);
  // Read into a fresh simulation and take it only when everything has been read: a refused
  // checkpoint leaves this one as it was.
  Simulation s(Config{}, NoSample{});
  Reader rd{bytes, fmt::header_size, source};
  std::uint64_t n = 0;
  rd(n);
  if (n > bytes.size() - rd.at)
    throw checkpoint_error("checkpoint '" + source + "': scene text of " + std::to_string(n) + " bytes runs past the end");
  apply_text(s.cfg_, bytes.substr(rd.at, std::size_t(n)), "checkpoint '" + source + "' scene");
  rd.at += std::size_t(n);
  s.serialise_state(rd);
  s.serialise_timers(rd);
  if (rd.at != bytes.size())
    throw checkpoint_error("checkpoint '" + source + "': " + std::to_string(bytes.size() - rd.at) +
                           " bytes left after the last record (written by another version of thmc_dem?)");
  s.check_records(source);
  s.set_masses();
  *this = std::move(s);
}

// A checkpoint whose checksums hold can still carry records that do not fit together (written by
// a damaged program, or altered and resealed): refuse those before the first step reads them.
void Simulation::check_records(const std::string& source) const {
  const auto refuse = [&](const std::string& what) {
    throw checkpoint_error("checkpoint '" + source + "': inconsistent records: " + what);
  };
  const std::size_t n = r_.size();
  const std::vector<Vec>* per_particle[] = {&x_, &v_, &w_, &f_, &t_, &x_ref_, &fw_};
  for (const std::vector<Vec>* a : per_particle)
    if (a->size() != n) refuse(std::to_string(a->size()) + " vectors for " + std::to_string(n) + " particles");
  if (stress_share_.size() != n && !stress_share_.empty())
    refuse(std::to_string(stress_share_.size()) + " stress shares for " + std::to_string(n) + " particles");
  for (std::size_t k = 0; k < n; ++k) {
    if (!(r_[k] > 0 && std::isfinite(r_[k]))) refuse("particle " + std::to_string(k) + " has radius " + number(r_[k]) + " m");
    for (const std::vector<Vec>* a : per_particle) {
      const Vec& u = (*a)[k];
      if (!(std::isfinite(u.x) && std::isfinite(u.y) && std::isfinite(u.z)))
        refuse("particle " + std::to_string(k) + " has a non-finite position, velocity or force");
    }
  }
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    const Contact& k = contacts_[c];
    if (!(k.i < k.j && k.j < n))
      refuse("contact " + std::to_string(c) + " joins particles " + std::to_string(k.i) + " and " +
             std::to_string(k.j) + " of " + std::to_string(n));
    if (k.bond < -1 || (k.bond >= 0 && std::size_t(k.bond) >= bonds_.size()))
      refuse("contact " + std::to_string(c) + " refers to bond " + std::to_string(k.bond) + " of " +
             std::to_string(bonds_.size()));
    try {
      thmc::validate_state(k.state);
    } catch (const thmc::invalid_argument& e) {
      refuse("contact " + std::to_string(c) + ": " + e.what());
    }
  }
  for (std::size_t b = 0; b < bonds_.size(); ++b)
    if (!(bonds_[b].i < bonds_[b].j && bonds_[b].j < n))
      refuse("bond " + std::to_string(b) + " joins particles " + std::to_string(bonds_[b].i) + " and " +
             std::to_string(bonds_[b].j) + " of " + std::to_string(n));
  if (static_cast<unsigned>(stage_) > static_cast<unsigned>(Stage::done))
    refuse("stage code " + std::to_string(static_cast<unsigned>(stage_)));
  if (!(dt_ >= 0 && std::isfinite(dt_))) refuse("time step " + number(dt_) + " s");
}

}  // namespace dem
