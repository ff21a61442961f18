// libFuzzer target: the reference DEM's checkpoint reader, through its public entry point
// dem::Simulation::resume (examples/dem/src/protocol.cpp). Bytes in: either dem::config_error
// (a clear message; checkpoint_error is one), or a restored simulation whose arrays agree in size
// and whose contact and bond records refer to existing particles and bonds, with positive radii.
//
// Every input is read twice: as it is (the header and its checksums), and resealed, i.e. with
// the payload size and both CRC-32s of dem::checkpoint_format recomputed, so that mutations reach
// the payload's parser behind the checksums.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "dem.hpp"
#include "fuzz_common.hpp"

namespace {

std::string checkpoint_path() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string p = std::string(dir != nullptr && *dir != '\0' ? dir : "/tmp") + "/thmc_fuzz_checkpoint_" +
                    std::to_string(static_cast<long>(getpid())) + ".bin";
    return p;
  }();
  return path;
}

void write_file(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) fuzz::fail("fuzz_dem_checkpoint", "cannot write the checkpoint file");
  if (size > 0 && std::fwrite(data, 1, size, f) != size) fuzz::fail("fuzz_dem_checkpoint", "short write");
  std::fclose(f);
}

/// The input with a header that matches its payload (size and checksums).
std::string resealed(const std::uint8_t* data, std::size_t size) {
  namespace fmt = dem::checkpoint_format;
  std::string b(reinterpret_cast<const char*>(data), size);
  if (b.size() < fmt::header_size) return b;
  const std::uint64_t payload = b.size() - fmt::header_size;
  std::memcpy(&b[fmt::payload_size_at], &payload, sizeof payload);
  const std::uint32_t crc = fmt::crc32(b.data() + fmt::header_size, std::size_t(payload));
  std::memcpy(&b[fmt::payload_crc_at], &crc, sizeof crc);
  const std::uint32_t header_crc = fmt::crc32(b.data(), fmt::header_crc_at);
  std::memcpy(&b[fmt::header_crc_at], &header_crc, sizeof header_crc);
  return b;
}

void expect_consistent(const dem::Simulation& s) {
  const std::size_t n = s.size();
  if (s.positions().size() != n || s.velocities().size() != n || s.angular_velocities().size() != n ||
      s.forces().size() != n || s.torques().size() != n)
    fuzz::fail("Simulation::resume", "per-particle arrays of different sizes", double(n));
  for (const dem::Contact& c : s.contacts()) {
    if (!(c.i < c.j && c.j < n)) fuzz::fail("Simulation::resume", "contact refers to a missing particle", c.j);
    if (c.bond < -1 || (c.bond >= 0 && std::size_t(c.bond) >= s.bonds().size()))
      fuzz::fail("Simulation::resume", "contact refers to a missing bond", c.bond);
  }
  for (const dem::Bond& b : s.bonds())
    if (!(b.i < b.j && b.j < n)) fuzz::fail("Simulation::resume", "bond refers to a missing particle", b.j);
  for (std::size_t i = 0; i < n; ++i)
    if (!(s.radii()[i] > 0) || !std::isfinite(s.radii()[i]))
      fuzz::fail("Simulation::resume", "restored a non-positive or non-finite radius", s.radii()[i]);
}

void read_back(const std::string& path, const std::uint8_t* data, std::size_t size) {
  write_file(path, data, size);
  try {
    const dem::Simulation s = dem::Simulation::resume(path, {});
    expect_consistent(s);
    if (fuzz::tracing())
      std::fprintf(stderr, "restored: step %lld, stage %d, %zu particles, %zu contacts, %zu bonds\n",
                   static_cast<long long>(s.step_index()), static_cast<int>(s.stage()), s.size(), s.contacts().size(),
                   s.bonds().size());
  } catch (const dem::config_error& e) {
    if (std::string(e.what()).empty()) fuzz::fail("Simulation::resume", "config_error without a message");
    if (fuzz::tracing()) std::fprintf(stderr, "rejected: %s\n", e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\n==== %s: %s\n", typeid(e).name(), e.what());
    fuzz::fail("Simulation::resume", "exception other than dem::config_error");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = checkpoint_path();
  fuzz::run_input(data, size, [&] {
    read_back(path, data, size);
    const std::string sealed = resealed(data, size);
    if (sealed.compare(0, std::string::npos, reinterpret_cast<const char*>(data), size) != 0)
      read_back(path, reinterpret_cast<const std::uint8_t*>(sealed.data()), sealed.size());
  });
  std::remove(path.c_str());
  return 0;
}
