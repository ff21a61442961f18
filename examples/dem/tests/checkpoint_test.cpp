// Reference DEM checkpoints under faults. Each test breaks something and checks what must survive:
//
// - a truncated file, a flipped bit, another format version or another data layout is refused with
//   a message that names the file and says what is wrong, and the simulation it was read into is
//   left as it was;
// - a write that fails (file-size limit: EFBIG, as on a full disk) leaves the previous checkpoint
//   byte for byte, and no temporary file; the thmc_dem binary stops with a message naming the file
//   and the checkpoint to resume from, and the run resumed from it ends bit-identical to a run never
//   interrupted;
// - a thmc_dem process killed (SIGKILL) at varied moments, while writing checkpoints among them,
//   always leaves a checkpoint that loads, and the run resumed from it ends with the same time
//   series and the same state, byte for byte, as the uninterrupted run.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "config.hpp"
#include "dem.hpp"
#include "temp_dir.hpp"

#ifndef THMC_DEM_EXE
#error "THMC_DEM_EXE (the thmc_dem binary) must be defined by the build"
#endif

namespace {

namespace fmt = dem::checkpoint_format;
using dem::Config;
using dem::Simulation;

using dem_test::temp_dir;

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

template <class T> void patch(std::string& b, std::size_t at, T v) { std::memcpy(&b[at], &v, sizeof v); }
template <class T> T field(const std::string& b, std::size_t at) {
  T v;
  std::memcpy(&v, b.data() + at, sizeof v);
  return v;
}
// After a header field is changed on purpose: a consistent header, so that the check of that
// field (not the header checksum) is what refuses the file.
void reseal_header(std::string& b) { patch<std::uint32_t>(b, fmt::header_crc_at, fmt::crc32(b.data(), fmt::header_crc_at)); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Byte-for-byte equality, reported as the first differing offset (not as the bytes).
::testing::AssertionResult same_bytes(const std::string& a, const std::string& b) {
  if (a == b) return ::testing::AssertionSuccess();
  std::size_t k = 0;
  while (k < a.size() && k < b.size() && a[k] == b[k]) ++k;
  return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size() << ", first difference at byte " << k;
}

// The message restore() refuses `bytes` with, read into `sim` (empty: accepted). A refused checkpoint
// must leave `sim` as it was.
std::string refusal(Simulation& sim, const std::string& bytes, const std::string& source) {
  const std::string before = sim.state_bytes();
  try {
    sim.restore(bytes, source);
  } catch (const dem::checkpoint_error& e) {
    EXPECT_TRUE(same_bytes(sim.state_bytes(), before)) << "a refused checkpoint changed the simulation";
    return e.what();
  }
  return "";
}

// The sample of these tests: 300 spheres, prepared once per process (fast settings, same physics).
class Checkpoints : public ::testing::Test {
 protected:
  static Config base() {
    Config c;
    c.particles = 300;
    c.prepare_strain_rate = 200;
    c.log_stress_rate = 3000;
    c.normalisation = "geometric";
    c.progress_interval = 0;
    c.salinity = 10;
    c.final_stress = 4e6;
    c.sample_file = dir_ + "/prepare/sample.bin";
    return c;
  }
  // The same run as thmc_dem command-line keys.
  static std::vector<std::string> keys(const std::string& out, std::int64_t interval, std::int64_t max_steps) {
    return {"sample.particles=300",       "sample.prepare_strain_rate=200", "load.log_stress_rate=3000",
            "hydrate.normalisation=geometric", "output.progress_interval=0", "hydrate.salinity=10",
            "load.final_stress=4e6",     "sample.file=" + dir_ + "/prepare/sample.bin",
            "output.dir=" + out,         "output.checkpoint_interval=" + std::to_string(interval),
            "numerics.max_steps=" + std::to_string(max_steps)};
  }
  // The sample comes from THMC_DEM_CHECKPOINT_SAMPLE when ctest has prepared it (once for all the
  // tests' processes, with these keys), else it is prepared here.
  static void SetUpTestSuite() {
    dir_ = temp_dir("suite");
    std::filesystem::create_directories(dir_ + "/prepare");
    const char* prepared = std::getenv("THMC_DEM_CHECKPOINT_SAMPLE");
    if (prepared && exists(prepared)) {
      std::filesystem::copy_file(prepared, dir_ + "/prepare/sample.bin");
    } else {
      Config c = base();
      c.sample_file.clear();
      c.test = "prepare";
      c.out = dir_ + "/prepare";
      Simulation s(c);
      s.run();
    }
    start_ = Simulation(base()).step_index();
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  // A checkpoint of a bonded sample a few hundred steps into loading.
  static std::string good_checkpoint() {
    Simulation s(base());
    s.advance(600);
    return s.checkpoint();
  }

  static std::string dir_;
  static std::int64_t start_;  // the step at which runs from the sample begin
};
std::string Checkpoints::dir_;
std::int64_t Checkpoints::start_ = 0;

// ---------------------------------------------------------------- the format

TEST(CheckpointFormat, Crc32IsTheStandardOne) {
  // The check value of CRC-32 (IEEE, as zlib) for "123456789"; continuing a sum equals one pass.
  EXPECT_EQ(fmt::crc32("123456789", 9), 0xCBF43926u);
  EXPECT_EQ(fmt::crc32("6789", 4, fmt::crc32("12345", 5)), 0xCBF43926u);
  EXPECT_EQ(fmt::crc32("", 0), 0u);
}

TEST(CheckpointFormat, StateLayoutComesFromTheDescriptors) {
  // Other feature compositions have other states: other fingerprints (and the sizes the header
  // records are sizeof, never a constant).
  using Full = thmc::ContactModel<double, thmc::feature::full>::State;  // the DEM's without environment updates
  using Grains = thmc::ContactModel<double, thmc::feature::particle_only>::State;
  EXPECT_EQ(thmc::state_layout_fingerprint<dem::State>(), thmc::state_layout_fingerprint<dem::State>());
  EXPECT_NE(thmc::state_layout_fingerprint<dem::State>(), thmc::state_layout_fingerprint<Full>());
  EXPECT_NE(thmc::state_layout_fingerprint<dem::State>(), thmc::state_layout_fingerprint<Grains>());
  EXPECT_NE(thmc::state_layout_fingerprint<Full>(), thmc::state_layout_fingerprint<Grains>());
}

TEST_F(Checkpoints, HeaderRecordsTheFormatAndTheLayout) {
  const std::string b = good_checkpoint();
  ASSERT_GT(b.size(), fmt::header_size);
  EXPECT_EQ(std::string(b.data(), 8), "THMCDEM7");
  EXPECT_EQ(field<std::uint32_t>(b, fmt::header_size_at), fmt::header_size);
  EXPECT_EQ(field<std::uint64_t>(b, fmt::payload_size_at), b.size() - fmt::header_size);
  EXPECT_EQ(field<std::uint32_t>(b, fmt::payload_crc_at), fmt::crc32(b.data() + fmt::header_size, b.size() - fmt::header_size));
  EXPECT_EQ(field<std::uint32_t>(b, fmt::state_size_at), sizeof(dem::State));
  EXPECT_EQ(field<std::uint64_t>(b, fmt::state_layout_at), thmc::state_layout_fingerprint<dem::State>());
  EXPECT_EQ(field<std::uint32_t>(b, fmt::header_crc_at), fmt::crc32(b.data(), fmt::header_crc_at));
  // Round trip: the same state, the same bytes.
  Simulation s(base());
  s.restore(b, "round trip");
  EXPECT_TRUE(same_bytes(s.checkpoint(), b));
}

// ---------------------------------------------------------------- damaged files

TEST_F(Checkpoints, TruncatedFileIsRefusedAndNamed) {
  // Breaks: the file ends early, at lengths inside the magic, the header, the scene text, the state
  // and one byte short. Survives: every one is refused with "truncated" and the file's name; the
  // simulation read into is unchanged; the whole file still loads.
  const std::string b = good_checkpoint();
  const std::uint64_t text = field<std::uint64_t>(b, fmt::header_size);
  const std::string dir = temp_dir("truncated");
  Simulation sim(base());
  for (std::size_t length : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(8), std::size_t(40),
                             fmt::header_size - 1, fmt::header_size, fmt::header_size + 1,
                             fmt::header_size + 8 + std::size_t(text) / 2, b.size() / 2, b.size() - 1}) {
    const std::string file = dir + "/checkpoint_" + std::to_string(length) + ".bin";
    write_bytes(file, b.substr(0, length));
    try {
      Simulation::resume(file, {});
      ADD_FAILURE() << length << " bytes: accepted";
    } catch (const dem::checkpoint_error& e) {
      EXPECT_TRUE(contains(e.what(), "'" + file + "'")) << e.what();
      EXPECT_TRUE(contains(e.what(), "truncated")) << e.what();
    }
    EXPECT_TRUE(contains(refusal(sim, b.substr(0, length), file), "truncated")) << length;
  }
  const std::string file = dir + "/whole.bin";
  write_bytes(file, b);
  EXPECT_NO_THROW(Simulation::resume(file, {}));
  std::filesystem::remove_all(dir);
}

TEST_F(Checkpoints, FlippedBitIsRefusedAndNamed) {
  // Breaks: one bit, at offsets in the magic, the version, every header field, the scene text, the
  // state and the last byte. Survives: every one is refused (bad magic / version / header checksum /
  // payload checksum mismatch, as the offset says) naming the file; the simulation is unchanged.
  const std::string b = good_checkpoint();
  Simulation sim(base());
  const std::string before = sim.state_bytes();
  std::vector<std::size_t> offsets = {0, 3, 7, 8, 12, 16, 24, 28, 32, 40, 48, 52, 59, 60, 63,
                                      fmt::header_size, fmt::header_size + 9, fmt::header_size + 200};
  for (std::size_t k = 1; k < 8; ++k) offsets.push_back(b.size() * k / 8);
  offsets.push_back(b.size() - 1);
  int refused = 0;
  for (std::size_t at : offsets)
    for (int bit : {0, 4, 7}) {
      std::string damaged = b;
      damaged[at] = char(damaged[at] ^ (1 << bit));
      const std::string message = refusal(sim, damaged, "flip.bin");
      const std::string where = "offset " + std::to_string(at) + " bit " + std::to_string(bit) + ": " + message;
      EXPECT_TRUE(contains(message, "checkpoint 'flip.bin': ")) << where;
      if (at < 7) EXPECT_TRUE(contains(message, "bad magic")) << where;
      else if (at == 7) EXPECT_TRUE(contains(message, "bad magic") || contains(message, "format version")) << where;
      else if (at < fmt::header_size) EXPECT_TRUE(contains(message, "header checksum mismatch")) << where;
      else EXPECT_TRUE(contains(message, "checksum mismatch (stored")) << where;
      refused += !message.empty();
    }
  EXPECT_EQ(refused, int(3 * offsets.size()));
  EXPECT_TRUE(same_bytes(sim.state_bytes(), before));
  EXPECT_TRUE(refusal(sim, b, "intact.bin").empty());  // the undamaged file loads
}

// Records whose checksums hold but which do not fit together (a radius below zero, a contact or
// bond naming a particle that does not exist), as an altered and resealed file carries them: the
// reader refuses them, naming the record, instead of crashing in the first step.
TEST_F(Checkpoints, ResealedInconsistentRecordsAreRefused) {
  Simulation s(base());
  s.advance(600);
  const std::string good = s.checkpoint();
  ASSERT_FALSE(s.contacts().empty());
  const auto reseal = [](std::string& b) {
    patch<std::uint32_t>(b, fmt::payload_crc_at, fmt::crc32(b.data() + fmt::header_size, b.size() - fmt::header_size));
    reseal_header(b);
  };
  const auto find_bytes = [&](const void* p, std::size_t n) {
    return good.find(std::string(static_cast<const char*>(p), n), fmt::header_size);
  };
  Simulation reader(base());
  {  // the first particle's radius, made negative
    const double r0 = s.radii()[0];
    const std::size_t at = find_bytes(&r0, sizeof r0);
    ASSERT_NE(at, std::string::npos);
    std::string b = good;
    patch<double>(b, at, -r0);
    reseal(b);
    const std::string why = refusal(reader, b, "negative-radius.bin");
    EXPECT_TRUE(contains(why, "'negative-radius.bin'")) << why;
    EXPECT_TRUE(contains(why, "inconsistent records: particle")) << why;
    EXPECT_TRUE(contains(why, "radius -")) << why;
  }
  {  // the first contact's (i, j) made to name a particle beyond the last
    const std::uint32_t ij[2] = {s.contacts()[0].i, s.contacts()[0].j};
    const std::size_t at = find_bytes(ij, sizeof ij);
    ASSERT_NE(at, std::string::npos);
    std::string b = good;
    patch<std::uint32_t>(b, at + sizeof(std::uint32_t), std::uint32_t(s.size() + 7));
    reseal(b);
    const std::string why = refusal(reader, b, "missing-particle.bin");
    EXPECT_TRUE(contains(why, "'missing-particle.bin'")) << why;
    EXPECT_TRUE(contains(why, "joins particles")) << why;
    EXPECT_TRUE(contains(why, "of " + std::to_string(s.size()))) << why;
  }
  EXPECT_EQ(refusal(reader, good, "good.bin"), "");  // the unaltered checkpoint loads
}

TEST_F(Checkpoints, OtherVersionIsRefusedAndNamed) {
  // Breaks: the format version (an older "THMCDEM6" file, written before the checkpoint kept the
  // caveats met; a newer "THMCDEM8"), the contact state of
  // another feature composition (size and layout, as a build of another thmc would write), a layout
  // that differs at the same size, another record layout. Survives: each is refused with the
  // version or layout it has and the one this build expects.
  const std::string b = good_checkpoint();
  Simulation sim(base());
  std::string older = b;
  older[7] = '6';
  EXPECT_TRUE(contains(refusal(sim, older, "old.bin"),
                       "checkpoint 'old.bin': checkpoint format version 6, expected 7"));
  std::string newer = b;
  newer[7] = '8';
  EXPECT_TRUE(contains(refusal(sim, newer, "new.bin"), "checkpoint format version 8, expected 7"));

  using Other = thmc::ContactModel<double, thmc::feature::full>::State;  // one field fewer (no E_b)
  std::string other = b;
  patch<std::uint32_t>(other, fmt::state_size_at, sizeof(Other));
  patch<std::uint64_t>(other, fmt::state_layout_at, thmc::state_layout_fingerprint<Other>());
  reseal_header(other);
  const std::string m = refusal(sim, other, "other.bin");
  EXPECT_TRUE(contains(m, "checkpoint 'other.bin': contact state of " + std::to_string(sizeof(Other)) +
                              " bytes, this build's has " + std::to_string(sizeof(dem::State))))
      << m;

  std::string moved = b;
  patch<std::uint64_t>(moved, fmt::state_layout_at, thmc::state_layout_fingerprint<Other>());
  reseal_header(moved);
  EXPECT_TRUE(contains(refusal(sim, moved, "moved.bin"), "contact-state layout"));

  std::string records = b;
  patch<std::uint64_t>(records, fmt::record_layout_at, field<std::uint64_t>(b, fmt::record_layout_at) + 1);
  reseal_header(records);
  EXPECT_TRUE(contains(refusal(sim, records, "records.bin"), "record layout"));

  std::string swapped = b;  // the header of a machine of the other byte order
  std::reverse(swapped.begin() + fmt::byte_order_at, swapped.begin() + fmt::byte_order_at + 4);
  EXPECT_TRUE(contains(refusal(sim, swapped, "swapped.bin"), "written on a machine of the other byte order"));

  EXPECT_TRUE(contains(refusal(sim, "not a checkpoint at all", "text.bin"), "not a thmc_dem checkpoint (bad magic)"));
}

// ---------------------------------------------------------------- failed writes

// Runs `body` in a child process under a file-size limit of `limit` bytes (SIGXFSZ ignored: writes
// past the limit fail with EFBIG, as on a full disk); returns what the child wrote to its pipe.
template <class Body>
std::string under_file_size_limit(rlim_t limit, Body body) {
  int fds[2];
  if (::pipe(fds) != 0) return "pipe failed";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit r{limit, limit};
    std::string out = ::setrlimit(RLIMIT_FSIZE, &r) == 0 ? body() : "setrlimit failed";
    ssize_t ignored = ::write(fds[1], out.data(), out.size());
    (void)ignored;
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, std::size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return got;
}

TEST_F(Checkpoints, TheCaveatsMetResumeWithTheRun) {
  // A run outside the fitted range (25 wt%, above the most saline series) from a prepared sample
  // whose own scene is inside: the run has its own caveat (not the preparation's), and a
  // checkpoint of it resumes with that caveat (summary.json lists it) without printing its warning
  // again. Format 6 did not keep it: a resumed run lost the caveats met before the checkpoint.
  Config c = base();
  c.salinity = 25;
  c.temperature = 265;
  testing::internal::CaptureStderr();
  Simulation s(c);
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(contains(printed, "warning: salinity_above_data")) << printed;
  ASSERT_TRUE(s.fitted_range_caveats().has(thmc::Caveat::salinity_above_data));
  s.advance(50);
  const std::string bytes = s.checkpoint();

  Simulation back(base());  // 278 K, 10 wt%: inside the data, no caveat of its own
  EXPECT_TRUE(back.fitted_range_caveats().empty());
  testing::internal::CaptureStderr();
  back.restore(bytes, "caveats.bin");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(back.fitted_range_caveats(), s.fitted_range_caveats());
  EXPECT_EQ(back.state_bytes(), s.state_bytes());
}

TEST_F(Checkpoints, FailedWriteLeavesThePreviousCheckpoint) {
  // Breaks: the file-size limit stops the write of a newer checkpoint at its first byte, inside it,
  // or at its last byte. Survives: write_atomically reports the file and the system's reason; the
  // previous checkpoint is unchanged byte for byte and loads; no temporary file is left.
  const std::string dir = temp_dir("full");
  const std::string path = dir + "/checkpoint.bin";
  Simulation sim(base());
  sim.advance(300);
  const std::string previous = sim.checkpoint();
  dem::write_atomically(path, previous);
  sim.advance(300);
  const std::string newer = sim.checkpoint();
  ASSERT_GT(newer.size(), 4096u);
  for (rlim_t limit : {rlim_t(0), rlim_t(4096), rlim_t(newer.size() - 1)}) {
    const std::string message = under_file_size_limit(limit, [&]() -> std::string {
      try {
        dem::write_atomically(path, newer);
      } catch (const dem::io_error& e) {
        return e.what();
      }
      return "";
    });
    const std::string where = "limit " + std::to_string(limit) + ": " + message;
    EXPECT_TRUE(contains(message, "cannot write '" + path + "'")) << where;
    EXPECT_TRUE(contains(message, "'" + path + ".tmp' failed: File too large")) << where;
    EXPECT_TRUE(contains(message, "is left as it was")) << where;
    EXPECT_TRUE(same_bytes(dem::read_file(path), previous)) << where;
    EXPECT_FALSE(exists(path + ".tmp")) << where;
    EXPECT_NO_THROW(Simulation::resume(path, {})) << where;
  }
  // The same write without a limit succeeds (the failures above are the limit's).
  EXPECT_TRUE(under_file_size_limit(RLIM_INFINITY, [&]() -> std::string {
                dem::write_atomically(path, newer);
                return "ok";
              }) == "ok");
  EXPECT_TRUE(same_bytes(dem::read_file(path), newer));
  std::filesystem::remove_all(dir);
}

// ---------------------------------------------------------------- the thmc_dem binary

// A thmc_dem process with stdout and stderr in `log`, under a file-size limit when limit > 0.
pid_t start_dem(const std::vector<std::string>& args, const std::string& log, rlim_t limit = 0) {
  std::vector<std::string> all = {THMC_DEM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
    if (limit > 0) {
      const rlimit r{limit, limit};
      ::setrlimit(RLIMIT_FSIZE, &r);  // thmc_dem itself ignores SIGXFSZ
    }
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_dem(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}
// The wait status of a thmc_dem that ran until numerics.max_steps stopped it (exit status 3).
constexpr int stopped_at_max_steps = 3 << 8;

std::int64_t step_of(const std::string& checkpoint) { return Simulation::resume(checkpoint, {}).step_index(); }

TEST_F(Checkpoints, BinaryStopsAtAFailedCheckpointAndResumesBitIdentically) {
  // Breaks: a file-size limit that the checkpoints of the running thmc_dem outgrow (as a disk that
  // fills up) from the third on. Survives: the run stops (exit status 1) at that checkpoint with a
  // message naming the file, the reason and the checkpoint to resume from (the one before); that
  // checkpoint loads; resumed without the limit, the run ends with the time series and the state of
  // a run never interrupted, byte for byte.
  const std::string dir = temp_dir("binary_full");
  const std::int64_t interval = 200, end = start_ + 2400;
  ASSERT_EQ(wait_dem(start_dem(keys(dir + "/whole", interval, end), dir + "/whole.log")), stopped_at_max_steps)
      << dem::read_file(dir + "/whole.log");
  // The checkpoints the run will write (the same scene text as the binary's: the same sizes); the
  // limit lets the first two through and stops the first one that reaches it.
  Config c = base();
  c.out = dir + "/split";
  c.checkpoint_interval = interval;
  c.max_steps = end;
  Simulation probe(c);
  std::vector<std::pair<std::int64_t, std::size_t>> written;  // step, size
  rlim_t limit = 0;
  std::size_t fails = 0;
  while (probe.step_index() < end && fails == 0) {
    probe.advance(std::min(interval - probe.step_index() % interval, end - probe.step_index()));
    written.emplace_back(probe.step_index(), probe.checkpoint().size());
    if (written.size() == 2) limit = std::max(written[0].second, written[1].second) + 1;
    if (written.size() > 2 && written.back().second >= limit) fails = written.size() - 1;
  }
  ASSERT_GT(fails, 0u) << "no checkpoint outgrows the first two";
  const int status = wait_dem(start_dem(keys(dir + "/split", interval, end), dir + "/split.log", limit));
  const std::string log = dem::read_file(dir + "/split.log");
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << log;
  const std::string file = dir + "/split/checkpoint.bin";
  EXPECT_TRUE(contains(log, "thmc_dem: error: cannot write '" + file + "': write '" + file + ".tmp' failed: File too large")) << log;
  const auto held = log.find("' holds step ");
  ASSERT_NE(held, std::string::npos) << log;
  EXPECT_TRUE(contains(log, "resume with --restart " + file)) << log;
  EXPECT_TRUE(contains(log, "the run stops at step " + std::to_string(written[fails].first))) << log;
  const std::int64_t step = std::stoll(log.substr(held + 13));
  EXPECT_EQ(step, written[fails - 1].first);
  EXPECT_EQ(step_of(file), step);
  EXPECT_FALSE(exists(file + ".tmp"));
  ASSERT_EQ(wait_dem(start_dem({"--restart", file}, dir + "/resume.log")), stopped_at_max_steps) << dem::read_file(dir + "/resume.log");
  EXPECT_TRUE(same_bytes(dem::read_file(dir + "/split/timeseries.csv.partial"),
                         dem::read_file(dir + "/whole/timeseries.csv.partial")));
  EXPECT_TRUE(same_bytes(Simulation::resume(file, {}).state_bytes(),
                         Simulation::resume(dir + "/whole/checkpoint.bin", {}).state_bytes()));
  std::filesystem::remove_all(dir);
}

TEST_F(Checkpoints, BinaryRefusesADamagedCheckpoint) {
  // Breaks: --restart from a truncated checkpoint. Survives: exit status 4 and the file named.
  const std::string dir = temp_dir("binary_damaged");
  const std::string b = good_checkpoint();
  write_bytes(dir + "/checkpoint.bin", b.substr(0, b.size() - 100));
  const int status = wait_dem(start_dem({"--restart", dir + "/checkpoint.bin"}, dir + "/log"));
  const std::string log = dem::read_file(dir + "/log");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 4) << log;
  EXPECT_TRUE(contains(log, "thmc_dem: checkpoint '" + dir + "/checkpoint.bin': truncated: ")) << log;
  std::filesystem::remove_all(dir);
}

TEST_F(Checkpoints, KilledProcessLeavesALoadableCheckpointAndResumesBitIdentically) {
  // Breaks: SIGKILL of a running thmc_dem that writes a checkpoint every 100 steps, again and again:
  // while a checkpoint is being written (checkpoint.bin.tmp seen, 1st or 2nd write of the process)
  // and at times after the start (0 to 30 ms). Survives: after every kill checkpoint.bin loads and
  // is never older than before; the run resumed from it, to the end, has the same
  // timeseries.csv.partial and final state, byte for byte, as the run never interrupted.
  const std::string dir = temp_dir("kill");
  const std::int64_t interval = 100, end = start_ + 2000;
  ASSERT_EQ(wait_dem(start_dem(keys(dir + "/whole", interval, end), dir + "/whole.log")), stopped_at_max_steps)
      << dem::read_file(dir + "/whole.log");
  const std::string out = dir + "/killed", file = out + "/checkpoint.bin", tmp = file + ".tmp";
  // A temporary file left by a kill inside a write is removed before the next start only so that the
  // next kill's landing can be seen; a run that finds one overwrites it (checked at the end).
  auto launch = [&]() {
    std::filesystem::remove(tmp);
    return exists(file) ? start_dem({"--restart", file}, dir + "/killed.log")
                        : start_dem(keys(out, interval, end), dir + "/killed.log");
  };
  struct Plan {
    int write;      // kill while the write-th checkpoint of this process is being written (0: by time)
    int delay_ms;   // else kill this long after the start
  };
  const std::vector<Plan> plans = {{1, 0}, {0, 0}, {2, 0}, {0, 5}, {1, 0}, {0, 30}, {2, 0}, {0, 2},
                                   {1, 0}, {0, 12}, {2, 0}, {1, 0}};
  int killed = 0, mid_write = 0;
  std::int64_t last = -1;
  for (const Plan& plan : plans) {
    const pid_t pid = launch();
    bool finished = false;
    if (plan.write > 0) {  // wait for the write-th appearance of the temporary file
      int seen = 0;
      bool present = false;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
      while (seen < plan.write && std::chrono::steady_clock::now() < give_up) {
        const bool now = exists(tmp);
        if (now && !present) ++seen;
        present = now;
        if (!now && ::waitpid(pid, nullptr, WNOHANG) == pid) {
          finished = true;
          break;
        }
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(plan.delay_ms));
    }
    if (finished) break;  // the run reached its end before the kill
    ::kill(pid, SIGKILL);
    const int status = wait_dem(pid);
    if (!WIFSIGNALED(status)) break;  // it ended by itself first
    ++killed;
    mid_write += exists(tmp) ? 1 : 0;  // killed before the rename: the old checkpoint must be whole
    if (!exists(file)) continue;       // killed before its first checkpoint
    std::int64_t step = -1;
    EXPECT_NO_THROW(step = step_of(file)) << "after kill " << killed;
    EXPECT_GE(step, last) << "after kill " << killed;
    last = step;
  }
  EXPECT_GE(killed, 6);
  EXPECT_GE(mid_write, 1) << "no kill landed inside a checkpoint write";
  RecordProperty("kills", killed);
  RecordProperty("kills_inside_a_write", mid_write);
  std::printf("%d kills, %d inside a checkpoint write, last checkpoint at step %lld of %lld\n", killed, mid_write,
              static_cast<long long>(last), static_cast<long long>(end));
  // The run to its end, past a stale temporary file of garbage.
  ASSERT_TRUE(exists(file));
  write_bytes(tmp, std::string(1000, 'x'));
  ASSERT_EQ(wait_dem(start_dem({"--restart", file}, dir + "/killed.log")), stopped_at_max_steps) << dem::read_file(dir + "/killed.log");
  EXPECT_FALSE(exists(tmp));
  EXPECT_TRUE(same_bytes(dem::read_file(out + "/timeseries.csv.partial"),
                         dem::read_file(dir + "/whole/timeseries.csv.partial")));
  const Simulation resumed = Simulation::resume(file, {}), whole = Simulation::resume(dir + "/whole/checkpoint.bin", {});
  EXPECT_EQ(resumed.step_index(), end);
  EXPECT_TRUE(same_bytes(resumed.state_bytes(), whole.state_bytes()));
  std::filesystem::remove_all(dir);
}

}  // namespace
