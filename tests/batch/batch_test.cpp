// The batched contact law (thmc/batch.hpp) against the scalar law it reproduces
// (ContactModel::update), lane for lane.
//
// Random contacts in every state (unbonded apart, touching, bonded apart, bonded overlapping,
// bonds that break during the history, bonds broken before it, bonds created part way, so a
// first step late in the history; coincident centres, a normal reversed within a step, normals
// near reversal, spins fast enough for the sine branch of the history rotation; half mixed within
// every block, half grouped by kind so that uniform blocks occur at every width), over host-style
// histories: positions x_n advanced by velocities v_(n-1/2), velocities kicked every step, some
// pairs turning rigidly about a random axis. Both kernels see the same kinematics every step;
// forces, torques and every state field (thmc::for_each_field) must agree to 1e-14 relative in
// double (8 ulp in float), codes and breakage steps exactly; each contact's breakage step, side
// and term are compared, and the number of bit-identical steps is printed with the worst
// relative difference.
//
// THMC_BATCH_CONTACTS sets the contacts per composition (default 100003, odd so that blocks end
// in a remainder; 20003 under AddressSanitizer; 1e6 for the full run), THMC_BATCH_SEED the seed; THMC_BATCH_EXACT=1 makes any difference in any bit a failure (what a
// build without floating-point contraction gives).
#include <thmc/batch.hpp>
#include <thmc/host.hpp>
#include <thmc/law.hpp>

#include <gtest/gtest.h>

#include "support/pair_motion.hpp"
#include "support/same_fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace {

namespace feature = thmc::feature;
namespace simd = thmc::batch::simd;

long long env_number(const char* name, long long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? static_cast<long long>(std::strtod(v, nullptr)) : fallback;
}

// ---- flattening a state for comparison ----

struct Field {
  const char* name;
  double c[3];
  int n;       // components (1 or 3)
  bool exact;  // a code or an integer: compared exactly
};
struct Fields {
  Field f[40];
  int count = 0;
};

template <class T>
void add_field(Fields& out, const char* name, const T& v) {
  Field& f = out.f[out.count++];
  f.name = name;
  f.n = 1;
  f.exact = true;
  if constexpr (std::is_floating_point_v<T>) {
    f.c[0] = static_cast<double>(v);
    f.exact = false;
  } else if constexpr (std::is_enum_v<T>) {
    f.c[0] = static_cast<double>(static_cast<int>(v));
  } else if constexpr (std::is_integral_v<T>) {
    f.c[0] = static_cast<double>(v);
  } else {  // Vec3
    f.c[0] = static_cast<double>(v.x);
    f.c[1] = static_cast<double>(v.y);
    f.c[2] = static_cast<double>(v.z);
    f.n = 3;
    f.exact = false;
  }
}

template <class State>
Fields flatten(const State& s) {
  Fields out;
  thmc::for_each_field(s, [&](const thmc::FieldInfo& info, const auto& v) { add_field(out, info.name, v); });
  return out;
}

template <class Forces>
void add_forces(Fields& out, const Forces& f) {  // the forces' fields (and the energy increments, with the budget)
  thmc::for_each_field(f, [&](const thmc::FieldInfo& info, const auto& v) { add_field(out, info.name, v); });
}

#if defined(__SANITIZE_ADDRESS__)
constexpr long long kDefaultContacts = 20003;  // instrumented: the same cases, fewer contacts
#else
constexpr long long kDefaultContacts = 100003;
#endif

bool exact_mode() {
  static const bool exact = env_number("THMC_BATCH_EXACT", 0) != 0;
  return exact;
}

struct Comparison {
  double worst = 0;            // largest |a - b| / scale
  const char* worst_field = "";
  long long values = 0, identical = 0;
};

// a, b agree when every component differs by at most tol times the larger magnitude of the two
// (the vector's norm for a vector). Returns the name of the first field that does not.
const char* compare(const Fields& a, const Fields& b, double tol, Comparison& c) {
  if (a.count != b.count) return "field count";
  for (int i = 0; i < a.count; ++i) {
    const Field& x = a.f[i];
    const Field& y = b.f[i];
    double nx = 0, ny = 0;
    for (int k = 0; k < x.n; ++k) {
      nx += x.c[k] * x.c[k];
      ny += y.c[k] * y.c[k];
    }
    const double scale = std::max(std::sqrt(nx), std::sqrt(ny));
    bool same = true;
    for (int k = 0; k < x.n; ++k) {
      ++c.values;
      const bool bits_equal = std::memcmp(&x.c[k], &y.c[k], sizeof(double)) == 0 || x.c[k] == y.c[k];
      c.identical += bits_equal;
      if (bits_equal) continue;
      if (x.exact || !(std::isfinite(x.c[k]) && std::isfinite(y.c[k]))) return x.name;
      const double rel = std::fabs(x.c[k] - y.c[k]) / scale;
      if (rel > c.worst) {
        c.worst = rel;
        c.worst_field = x.name;
      }
      if (!(rel <= tol) || exact_mode()) same = false;
    }
    if (!same) return x.name;
  }
  return nullptr;
}

// ---- random histories ----

enum Kind {
  unbonded_apart,
  touching,
  bonded_apart,
  bonded_overlapping,
  breaking,
  broken,
  bonded_later,  // bond created at step kLateStep: a first step part way
  coincident,    // centres coincide at step 0 (first call) and at kDegenerateStep
  reversal,      // the normal is reversed within step kDegenerateStep
  near_reversal, // turned to within ~1e-8 rad (or less) of a reversal at kDegenerateStep
  fast_spin,     // spin angle per step above 1e-3 rad (sine branch), bonded
  kinds
};
const char* const kKindNames[kinds] = {"unbonded apart", "touching",   "bonded apart",  "bonded overlapping",
                                       "breaking",       "broken",     "bonded later",  "coincident",
                                       "reversal",       "near reversal", "fast spin"};

constexpr int kSteps = 8;
constexpr int kLateStep = 3;
constexpr int kEnvironmentStep = 5;  // T, P, w change before this step (environment updates)
constexpr int kDegenerateStep = 5;
constexpr double kDt = 1e-6;

using D3 = thmc::Vec3<double>;

struct Pair {
  Kind kind;
  D3 x_i, x_j, v_i, v_j, w_i, w_j;
  double r_i, r_j;
  D3 spin_axis;     // rigid turn of the pair (rad/s), zero for most
  D3 last_d;        // x_j - x_i as passed at the previous step
  thmc::BondProperties<double> bond;
};

struct Rng {
  std::mt19937_64 g;
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  D3 unit() {
    for (;;) {
      const D3 v{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
      const double n = thmc::norm(v);
      if (n > 0.1 && n <= 1) return v * (1 / n);
    }
  }
  D3 ball(double scale) { return unit() * (scale * uniform(0, 1)); }
};

Pair make_pair(Kind kind, Rng& rng) {
  Pair p{};
  p.kind = kind;
  p.r_i = 1e-4 * rng.uniform(0.8, 1.2);
  p.r_j = 1e-4 * rng.uniform(0.8, 1.2);
  const D3 u = rng.unit();
  double gap = 0;
  switch (kind) {
    case unbonded_apart: gap = rng.uniform(2e-6, 2e-5); break;
    case touching: gap = -rng.uniform(1e-8, 2e-6); break;
    case bonded_apart: case bonded_later: gap = rng.uniform(3e-7, 5e-6); break;
    case fast_spin: gap = rng.uniform(-1e-6, 5e-6); break;
    case bonded_overlapping: gap = -rng.uniform(1e-8, 2e-6); break;
    default: gap = rng.uniform(-1e-6, 1e-6); break;
  }
  p.x_i = D3{rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3)};
  p.x_j = p.x_i + u * (p.r_i + p.r_j + gap);
  p.v_i = rng.ball(0.05);
  p.v_j = rng.ball(0.05);
  p.w_i = rng.ball(300);
  p.w_j = rng.ball(300);
  if (rng.uniform(0, 1) < 0.3) p.spin_axis = rng.ball(2e3);
  if (kind == fast_spin) {
    const D3 spin = u * rng.uniform(1.5e3, 3e4) * (rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0);
    p.w_i = p.w_i + spin;
    p.w_j = p.w_j + spin;
  }
  // Bond constants: K_nb, K_rb of the size of a 0.1 mm grain pair's cement; strong unless breaking.
  const double rb = 0.9 * std::min(p.r_i, p.r_j);
  const double kn = rng.log_uniform(5e4, 5e5);
  p.bond = {kn, kn * rb * rb * rng.log_uniform(0.05, 5), 1e3, 1e4, rb};
  if (kind == breaking) {
    const double strength = rng.log_uniform(3e-4, 0.3);  // N: breaks within the history at various steps
    p.bond.tensile_resistance = strength * rng.log_uniform(0.1, 1);
    p.bond.compressive_resistance = strength * rng.log_uniform(1, 10);
    if (rng.uniform(0, 1) < 0.3) {  // rolling / twisting dominated
      const D3 roll = rng.ball(3e4);
      p.w_i = p.w_i + roll;
    }
  }
  return p;
}

// The kinematics of step `step`, then the motion to the next step (leapfrog: x_(n+1) = x_n + v dt).
thmc::PairKinematics<double> kinematics_at(Pair& p, int step) {
  D3 x_j = p.x_j;
  if (p.kind == coincident && (step == 0 || step == kDegenerateStep)) x_j = p.x_i;
  if (step == kDegenerateStep && (p.kind == reversal || p.kind == near_reversal)) {
    const D3 d = p.last_d;  // reversed against the normal of the previous step
    D3 flipped = p.x_i - d;
    if (p.kind == near_reversal) {
      // Off the exact reversal by a tiny tangential displacement: 1 + a.b from 0 to ~1e-12.
      const double tilt = std::pow(10.0, -4 - 5 * std::fmod(p.r_j * 1e9, 1.0));  // 1e-4 .. 1e-9 rad
      D3 t = thmc::cross(d, D3{0.3, -0.5, 0.8});
      t = t * (tilt * thmc::norm(d) / thmc::norm(t));
      flipped = flipped + t;
    }
    p.x_j = flipped;
    x_j = flipped;
  }
  p.last_d = x_j - p.x_i;
  return {p.x_i, x_j, p.v_i, p.v_j, p.w_i, p.w_j, p.r_i, p.r_j};
}

void advance(Pair& p, Rng& rng) {
  if (thmc::dot(p.spin_axis, p.spin_axis) > 0) {  // rigid turn about the pair's centre
    const D3 c = (p.x_i + p.x_j) * 0.5;
    p.v_i = p.v_i + (thmc::cross(p.spin_axis, p.x_i - c) - p.v_i) * 0.5;
    p.v_j = p.v_j + (thmc::cross(p.spin_axis, p.x_j - c) - p.v_j) * 0.5;
  }
  p.x_i = p.x_i + p.v_i * kDt;
  p.x_j = p.x_j + p.v_j * kDt;
  p.v_i = p.v_i + rng.ball(0.01);
  p.v_j = p.v_j + rng.ball(0.01);
  p.w_i = p.w_i + rng.ball(30);
  p.w_j = p.w_j + rng.ball(30);
}

template <class Real>
thmc::Vec3<Real> to_real(const D3& v) {
  return {static_cast<Real>(v.x), static_cast<Real>(v.y), static_cast<Real>(v.z)};
}
template <class Real>
thmc::PairKinematics<Real> to_real(const thmc::PairKinematics<double>& k) {
  return {to_real<Real>(k.position_i),         to_real<Real>(k.position_j),
          to_real<Real>(k.velocity_i),         to_real<Real>(k.velocity_j),
          to_real<Real>(k.angular_velocity_i), to_real<Real>(k.angular_velocity_j),
          static_cast<Real>(k.radius_i),       static_cast<Real>(k.radius_j)};
}

// What the histories went through, counted on the scalar side: the test fails if a state it
// claims to cover never occurred.
struct Coverage {
  long long touching = 0, intact = 0, intact_apart = 0, intact_overlapping = 0, breaking = 0, broken = 0,
            first = 0, first_late = 0, coincident = 0, reversed = 0, sine_branch = 0;
  long long by_mode[2][4] = {};
};

using thmc_test::same_fields;

template <class Real, unsigned Features, class Abi, template <class, bool, bool> class Grains = thmc::LinearParticle>
void run_equality(const char* label, std::size_t divisor) {
  using Batch = thmc::batch::ContactBatch<Real, Features, Abi, Grains>;
  using Model = typename Batch::Model;
  using State = typename Model::State;
  const auto contacts =
      std::max<std::size_t>(1, static_cast<std::size_t>(env_number("THMC_BATCH_CONTACTS", kDefaultContacts)) / divisor);
  const auto seed = static_cast<std::uint64_t>(env_number("THMC_BATCH_SEED", 20261216));
  const double tol = std::is_same_v<Real, double> ? 1e-14 : 8 * std::numeric_limits<float>::epsilon();

  Rng rng{std::mt19937_64(seed + Features * 7919 + Batch::width * 104729 + sizeof(Real))};
  std::vector<Pair> pairs(contacts);
  for (std::size_t c = 0; c < contacts; ++c) {
    // The first half mixes the kinds within every block, the second half runs kind by kind, so
    // blocks of one kind (every lane touching, every bond holding) take the batch's uniform paths.
    const std::size_t half = contacts / 2;
    Kind kind = static_cast<Kind>(c < half ? c % kinds : (c - half) * kinds / (contacts - half));
    if (!Model::has_bond && kind != coincident && kind != reversal && kind != near_reversal && kind != touching &&
        kind != fast_spin)
      kind = (c / kinds) % 2 ? touching : unbonded_apart;  // no bonds: apart and touching only
    pairs[c] = make_pair(kind, rng);
  }
  std::vector<State> scalar(contacts), batched;
  if constexpr (Model::has_bond) {
    for (std::size_t c = 0; c < contacts; ++c) {
      const Pair& p = pairs[c];
      const bool bonded = p.kind != unbonded_apart && p.kind != touching && p.kind != bonded_later &&
                          (p.kind < coincident || p.kind == fast_spin || c % 2 == 0);
      if (!bonded) continue;
      const thmc::BondProperties<Real> b{static_cast<Real>(p.bond.normal_stiffness),
                                         static_cast<Real>(p.bond.rolling_stiffness),
                                         static_cast<Real>(p.bond.tensile_resistance),
                                         static_cast<Real>(p.bond.compressive_resistance),
                                         static_cast<Real>(p.bond.bond_radius)};
      scalar[c] = Model::create_bond(scalar[c], b, Real(3e9));
      if (p.kind == broken) {
        scalar[c].bond_status = thmc::BondStatus::broken;
        scalar[c].breakage_step = -7;
        scalar[c].failure_side = thmc::FailureSide::compression;
        scalar[c].failure_term = thmc::FailureTerm::rolling;
      }
    }
  }
  batched = scalar;
  // A third path: states kept in SoA blocks, kinematics gathered from sphere arrays (sphere 2c is
  // contact c's i, 2c + 1 its j); it must give the AoS path's bits.
  const std::size_t W = Batch::width;
  std::vector<typename Batch::StateBlock> blocks((contacts + W - 1) / W);
  for (std::size_t c = 0; c < blocks.size() * W; ++c) Batch::set_lane(blocks[c / W], c % W, scalar[c < contacts ? c : 0]);
  std::vector<thmc::Vec3<Real>> sx(2 * contacts), sv(2 * contacts), sw(2 * contacts);
  std::vector<Real> sr(2 * contacts), sm(2 * contacts);
  // With damping: the pairs' masses (spheres of density 2500 kg/m^3).
  std::vector<thmc::PairMass<Real>> masses(contacts);
  std::vector<std::uint32_t> index_i(contacts), index_j(contacts);
  for (std::size_t c = 0; c < contacts; ++c) {
    index_i[c] = static_cast<std::uint32_t>(2 * c);
    index_j[c] = static_cast<std::uint32_t>(2 * c + 1);
  }
  long long gathered_mismatches = 0;

  typename Model::Parameters params{};
  if constexpr (Model::has_damping) {
    params.damping.normal_coefficient = Real(0.43);
    params.damping.tangential_coefficient = Real(0.2);
  }
  std::vector<thmc::PairKinematics<Real>> kin(contacts);
  std::vector<typename Model::Forces> f_scalar(contacts), f_batch(contacts);
  Coverage cov;
  Comparison cmp;
  long long failures = 0;
  for (int step = 0; step < kSteps; ++step) {
    if constexpr (Model::has_bond) {
      if (step == kLateStep) {
        for (std::size_t c = 0; c < contacts; ++c) {
          if (pairs[c].kind != bonded_later) continue;
          const auto& pb = pairs[c].bond;
          const thmc::BondProperties<Real> b{static_cast<Real>(pb.normal_stiffness),
                                             static_cast<Real>(pb.rolling_stiffness),
                                             static_cast<Real>(pb.tensile_resistance),
                                             static_cast<Real>(pb.compressive_resistance),
                                             static_cast<Real>(pb.bond_radius)};
          scalar[c] = Model::create_bond(scalar[c], b, Real(3e9));
          batched[c] = Model::create_bond(batched[c], b, Real(3e9));
          Batch::set_lane(blocks[c / W], c % W, Model::create_bond(Batch::get_lane(blocks[c / W], c % W), b, Real(3e9)));
        }
      }
      if constexpr (Model::has_environment_updates) {
        // A change of T, P, w: scalar on the AoS states, the block form on the SoA blocks.
        if (step == kEnvironmentStep) {
          thmc::HydrateProperties<Real> hydrate{};
          hydrate.youngs_modulus = Real(1.5e9);
          hydrate.compressive_strength = Real(4e6);
          hydrate.tensile_strength = Real(4e5);
          for (std::size_t c = 0; c < contacts; ++c) {
            scalar[c] = Model::update_environment(scalar[c], hydrate);
            batched[c] = Model::update_environment(batched[c], hydrate);
          }
          for (auto& block : blocks) Batch::update_environment(block, hydrate);
        }
      }
    }
    for (std::size_t c = 0; c < contacts; ++c) kin[c] = to_real<Real>(kinematics_at(pairs[c], step));
    const Real dt = step == 0 ? Real(0) : static_cast<Real>(kDt);
    // Reference: the scalar law, with what it went through.
    for (std::size_t c = 0; c < contacts; ++c) {
      const State before = scalar[c];
      const thmc::ContactFrame<Real> frame = thmc::contact_frame(kin[c], before.normal);
      const bool first = thmc::dot(before.normal, before.normal) == Real(0);
      const auto volume = [](Real r) { return Real(2500 * 4.18879020478639098) * r * r * r; };
      masses[c] = {volume(kin[c].radius_i), volume(kin[c].radius_j)};
      f_scalar[c] = Model::update(params, scalar[c], kin[c], masses[c], dt, step);
      cov.touching += frame.gap < 0;
      cov.first += first;
      cov.first_late += first && step > 0;
      cov.coincident += thmc::norm(kin[c].position_j - kin[c].position_i) < std::numeric_limits<Real>::min();
      cov.reversed += !first && !(Real(1) + thmc::dot(before.normal, frame.normal) >
                                  Real(64) * std::numeric_limits<Real>::epsilon());
      const Real angle = frame.mean_spin * dt;
      cov.sine_branch += !(angle * angle < Real(1e-6));
      if constexpr (Model::has_bond) {
        const bool intact = Model::bonded(before);
        cov.intact += intact;
        cov.intact_apart += intact && frame.gap >= 0;
        cov.intact_overlapping += intact && frame.gap < 0;
        cov.broken += before.bond_status == thmc::BondStatus::broken;
        const thmc::BondEvent<Real> e = thmc::bond_event<Model>(before, scalar[c]);
        if (e.broke) {
          ++cov.breaking;
          ++cov.by_mode[static_cast<int>(e.side)][static_cast<int>(e.term)];
        }
      }
    }
    Batch::update(params, batched.data(), kin.data(), contacts, dt, step, f_batch.data(), masses.data());
    for (std::size_t c = 0; c < contacts; ++c) {
      sx[2 * c] = kin[c].position_i;
      sx[2 * c + 1] = kin[c].position_j;
      sv[2 * c] = kin[c].velocity_i;
      sv[2 * c + 1] = kin[c].velocity_j;
      sw[2 * c] = kin[c].angular_velocity_i;
      sw[2 * c + 1] = kin[c].angular_velocity_j;
      sr[2 * c] = kin[c].radius_i;
      sr[2 * c + 1] = kin[c].radius_j;
    }
    for (std::size_t c = 0; c < contacts; ++c) {
      sm[2 * c] = masses[c].mass_i;
      sm[2 * c + 1] = masses[c].mass_j;
    }
    const typename Batch::Spheres spheres{sx.data(), sv.data(), sw.data(), sr.data(), sm.data()};
    for (std::size_t bl = 0; bl < blocks.size(); ++bl) {
      const std::size_t first = bl * W, count = std::min(W, contacts - first);
      typename Batch::ForcesBlock fb;
      const std::uint64_t broke = Batch::update(params, blocks[bl], spheres, index_i.data() + first,
                                                index_j.data() + first, count, dt, step, fb);
      for (std::size_t l = 0; l < count; ++l) {
        const State st = Batch::get_lane(blocks[bl], l);
        const typename Model::Forces fl = Batch::get_lane(fb, l);
        const bool broke_here = ((broke >> l) & 1u) != 0;
        bool broke_now = false;  // recorded in this step
        if constexpr (Model::has_bond)
          broke_now = st.bond_status == thmc::BondStatus::broken && st.breakage_step == step;
        gathered_mismatches += !same_fields(st, batched[first + l]) ||
                               std::memcmp(&fl, &f_batch[first + l], sizeof fl) != 0 || broke_here != broke_now;
      }
    }
    for (std::size_t c = 0; c < contacts; ++c) {
      Fields a = flatten(scalar[c]), b = flatten(batched[c]);
      add_forces(a, f_scalar[c]);
      add_forces(b, f_batch[c]);
      const char* bad = compare(a, b, tol, cmp);
      if (bad && failures++ < 5)
        ADD_FAILURE() << label << ": contact " << c << " (" << kKindNames[pairs[c].kind] << "), step " << step
                      << ": field " << bad << " differs";
    }
    for (Pair& p : pairs) advance(p, rng);
  }
  EXPECT_EQ(failures, 0) << label;
  EXPECT_EQ(gathered_mismatches, 0) << label << ": SoA blocks with gathered kinematics differ from the AoS path";
  std::printf("%s: W = %zu, %zu contacts x %d steps: %lld of %lld values bit-identical, worst relative "
              "difference %.3g (%s)\n",
              label, Batch::width, contacts, kSteps, cmp.identical, cmp.values, cmp.worst, cmp.worst_field);
  std::printf("  lane-steps: touching %lld, first %lld (late %lld), coincident %lld, reversed %lld, sine branch %lld\n",
              cov.touching, cov.first, cov.first_late, cov.coincident, cov.reversed, cov.sine_branch);
  // Every state the test claims to cover occurred.
  EXPECT_GT(cov.touching, 0);
  EXPECT_GT(cov.first_late + (Model::has_bond ? 0 : 1), 0);
  EXPECT_GT(cov.coincident, 0);
  EXPECT_GT(cov.reversed, 0);
  EXPECT_GT(cov.sine_branch, 0);
  if constexpr (Model::has_bond) {
    std::printf("  intact %lld (apart %lld, overlapping %lld), broken before %lld, breaking %lld: tension "
                "n/s/r/t %lld/%lld/%lld/%lld, compression %lld/%lld/%lld/%lld\n",
                cov.intact, cov.intact_apart, cov.intact_overlapping, cov.broken, cov.breaking, cov.by_mode[0][0],
                cov.by_mode[0][1], cov.by_mode[0][2], cov.by_mode[0][3], cov.by_mode[1][0], cov.by_mode[1][1],
                cov.by_mode[1][2], cov.by_mode[1][3]);
    EXPECT_GT(cov.intact_apart, 0);
    EXPECT_GT(cov.intact_overlapping, 0);
    EXPECT_GT(cov.broken, 0);
    EXPECT_GT(cov.by_mode[0][0] + cov.by_mode[1][0], 0);
    EXPECT_GT(cov.by_mode[0][1] + cov.by_mode[1][1], 0);
    EXPECT_GT(cov.by_mode[0][0] + cov.by_mode[0][1] + cov.by_mode[0][2] + cov.by_mode[0][3], 0);
    EXPECT_GT(cov.by_mode[1][0] + cov.by_mode[1][1] + cov.by_mode[1][2] + cov.by_mode[1][3], 0);
    if constexpr (Model::has_rolling) {
      EXPECT_GT(cov.by_mode[0][2] + cov.by_mode[1][2], 0);
    }
    // Breakage step, side and term of every contact.
    for (std::size_t c = 0; c < contacts; ++c) {
      ASSERT_EQ(scalar[c].bond_status, batched[c].bond_status) << c;
      ASSERT_EQ(scalar[c].breakage_step, batched[c].breakage_step) << c;
      ASSERT_EQ(scalar[c].failure_side, batched[c].failure_side) << c;
      ASSERT_EQ(scalar[c].failure_term, batched[c].failure_term) << c;
    }
  }
}

using Double8 = simd::fixed_abi<double, 8>;
using Float16 = simd::fixed_abi<float, 16>;

// The Table 2 composition in double and float takes THMC_BATCH_CONTACTS contacts, the others a quarter.
#define THMC_BATCH_CASE(name, Real, Features, Abi, divisor) \
  TEST(BatchEquality, name) { run_equality<Real, Features, Abi>(#name, divisor); }

THMC_BATCH_CASE(DoubleFull, double, feature::full, simd::native_abi<double>, 1)
THMC_BATCH_CASE(DoubleAll, double, feature::all, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleBondOnly, double, feature::bond, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleParticleOnly, double, feature::particle_only, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleParticleNoRollingTwisting, double, 0u, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleFullEightLanes, double, feature::full, Double8, 4)
THMC_BATCH_CASE(DoubleFullOneLane, double, feature::full, simd::scalar_abi, 4)
THMC_BATCH_CASE(FloatFull, float, feature::full, simd::native_abi<float>, 1)
THMC_BATCH_CASE(FloatParticleOnly, float, feature::particle_only, simd::native_abi<float>, 4)
THMC_BATCH_CASE(FloatFullSixteenLanes, float, feature::full, Float16, 4)
THMC_BATCH_CASE(FloatAll, float, feature::all, simd::native_abi<float>, 4)

// Hertz-Mindlin grains: the same law over lanes.
#define THMC_BATCH_HM_CASE(name, Real, Features, Abi, divisor) \
  TEST(BatchEquality, name) { run_equality<Real, Features, Abi, thmc::HertzMindlinParticle>(#name, divisor); }
THMC_BATCH_HM_CASE(HertzMindlinDoubleFull, double, feature::full, simd::native_abi<double>, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleAll, double, feature::all, simd::native_abi<double>, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleParticleOnly, double, feature::particle_only, simd::native_abi<double>, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleFullEightLanes, double, feature::full, Double8, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleFullOneLane, double, feature::full, simd::scalar_abi, 4)
THMC_BATCH_HM_CASE(HertzMindlinFloatFull, float, feature::full, simd::native_abi<float>, 4)

// The damping part (dashpots on both grain laws).
THMC_BATCH_CASE(DoubleFullDamping, double, feature::full | feature::damping, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleFullDampingEightLanes, double, feature::full | feature::damping, Double8, 4)
THMC_BATCH_CASE(DoubleFullDampingOneLane, double, feature::full | feature::damping, simd::scalar_abi, 4)
THMC_BATCH_CASE(FloatParticleOnlyDamping, float, feature::particle_only | feature::damping, simd::native_abi<float>, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleFullDamping, double, feature::full | feature::damping, simd::native_abi<double>, 4)
THMC_BATCH_HM_CASE(HertzMindlinFloatAllDamping, float, feature::all | feature::damping, simd::native_abi<float>, 4)

// The on-step law (hosts that pass v_n).
// The energy budget: the increments are lanes of the forces block, bit for bit the scalar's.
THMC_BATCH_CASE(DoubleAllEnergy, double, feature::all | feature::energy_budget, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleFullDampingEnergyEightLanes, double, feature::full | feature::damping | feature::energy_budget,
                Double8, 4)
THMC_BATCH_HM_CASE(HertzMindlinDoubleFullDampingEnergy, double,
                   feature::full | feature::damping | feature::energy_budget, simd::native_abi<double>, 4)
THMC_BATCH_CASE(FloatFullEnergyOneLane, float, feature::full | feature::energy_budget, simd::scalar_abi, 4)
THMC_BATCH_CASE(DoubleAllOnStep, double, feature::all | feature::on_step_velocities, simd::native_abi<double>, 4)
THMC_BATCH_CASE(DoubleFullOnStepEightLanes, double, feature::full | feature::on_step_velocities, Double8, 4)
THMC_BATCH_HM_CASE(HertzMindlinFloatFullOnStep, float, feature::full | feature::on_step_velocities,
                   simd::native_abi<float>, 4)

// AoS <-> SoA: a state and kinematics survive the round trip bit for bit, remainder lanes repeat
// contact 0, and store writes only the first count contacts.
TEST(BatchLayout, RoundTripAndRemainder) {
  using Batch = thmc::batch::ContactBatch<double, feature::all>;
  using Model = Batch::Model;
  const std::size_t W = Batch::width;
  std::vector<Model::State> states(W + 1);
  std::vector<thmc::PairKinematics<double>> kin(W + 1);
  for (std::size_t c = 0; c <= W; ++c) {
    Model::State& s = states[c];
    double v = 1.0 + static_cast<double>(c);
    thmc::for_each_field(s, [&](const thmc::FieldInfo&, auto& field) {
      using T = std::remove_reference_t<decltype(field)>;
      if constexpr (std::is_floating_point_v<T>) field = (v += 0.25);
      else if constexpr (std::is_enum_v<T>) field = static_cast<T>(1);
      else if constexpr (std::is_integral_v<T>) field = static_cast<T>(v += 1);
      else field = thmc::Vec3<double>{v += 1, v += 1, v += 1};
    });
    kin[c] = {{v, 1, 2}, {3, v, 4}, {5, 6, v}, {7, 8, 9}, {10, 11, 12}, {13, 14, v}, v, 2 * v};
  }
  Batch::StateBlock sb;
  Batch::KinematicsBlock kb;
  const std::size_t count = W > 1 ? W - 1 : 1;
  Batch::load(sb, kb, states.data(), kin.data(), count);
  for (std::size_t l = 0; l < W; ++l) {
    const Model::State back = Batch::get_lane(sb, l);
    EXPECT_EQ(std::memcmp(&back, &states[l < count ? l : 0], sizeof back), 0) << l;
    EXPECT_EQ(kb.radius_j[l], kin[l < count ? l : 0].radius_j) << l;
  }
  std::vector<Model::State> out(W + 1);
  std::memset(static_cast<void*>(out.data()), 0xab, out.size() * sizeof(Model::State));
  const std::vector<Model::State> untouched = out;
  Batch::store(sb, out.data(), count);
  for (std::size_t c = 0; c <= W; ++c) {
    if (c < count) EXPECT_EQ(std::memcmp(&out[c], &states[c], sizeof(Model::State)), 0) << c;
    else EXPECT_EQ(std::memcmp(&out[c], &untouched[c], sizeof(Model::State)), 0) << c;
  }
}

// A bond created on a touching contact clears the stored frame and keeps the particle sliders;
// when the spheres then part, the sliders' energy is lost: the step reports it as the parting
// dissipation |F|^2 / (2 k_s) - F . (v_t dt) / 2 (docs/physics.md section 16), alone and in a block
// whose other lanes still touch, to the bit.
TEST(BatchEnergy, ABondedContactThatPartsLosesItsSlidersAloneAndInABlock) {
  using Law = thmc::ContactModel<double, feature::full | feature::energy_budget>;
  using Batch = thmc::batch::LawBatch<Law>;
  const Law::Parameters params = thmc::ContactParameters<double>{};
  const double r = 1e-4, dt = 1e-8;
  // Touching and sheared along y for 20 steps (no rolling or twisting: a load of the shear slider alone).
  thmc::PairKinematics<double> k = thmc_test::pair_at(r, r, 2 * r - 2e-7);
  k.velocity_i = {0, 0.05, 0};
  Law::State s{};
  for (int n = 0; n < 20; ++n) s = Law::step(params, s, k, dt, n).state;
  ASSERT_GT(thmc::norm(s.particle_shear_force), 0.0);
  const Law::State bonded = Law::create_bond(s, thmc_test::test_bond());
  thmc::PairKinematics<double> apart = thmc_test::pair_at(r, r, 2 * r + 1e-9);
  apart.velocity_i = k.velocity_i;
  const Law::StepResult alone = Law::step(params, bonded, apart, dt, 20);
  const thmc::Vec3<double> f = bonded.particle_shear_force, du = thmc::Vec3<double>{0, 0.05, 0} * dt;
  const double ks = thmc::particle_stiffness(params.particle, r, r).shear;
  const double expected = thmc::dot(f, f) / (2 * ks) - thmc::dot(f, du) / 2;
  EXPECT_GT(expected, 0.0);
  EXPECT_NEAR(alone.forces.energy.sliding, expected, 1e-12 * expected);
  // The same contact in lane 0, the other lanes touching.
  std::vector<Law::State> states(Batch::width, s);
  std::vector<thmc::PairKinematics<double>> kin(Batch::width, k);
  states[0] = bonded;
  kin[0] = apart;
  std::vector<Law::Forces> forces(Batch::width);
  Batch::update(params, states.data(), kin.data(), Batch::width, dt, 20, forces.data());
  EXPECT_EQ(std::memcmp(&forces[0].energy, &alone.forces.energy, sizeof alone.forces.energy), 0)
      << forces[0].energy.sliding << " against " << alone.forces.energy.sliding;
  EXPECT_EQ(std::memcmp(&states[0], &alone.state, sizeof alone.state), 0);
}

// The block state stores exactly the fields of the scalar state: switched-off features take no
// space in the block either.
TEST(BatchLayout, SwitchedOffFeaturesTakeNoSpace) {
  using Full = thmc::batch::ContactBatch<double, feature::full>;
  using NoRT = thmc::batch::ContactBatch<double, feature::bond>;
  using Particle = thmc::batch::ContactBatch<double, 0u>;
  const std::size_t lane = sizeof(double) * Full::width;
  EXPECT_EQ(sizeof(Particle::StateBlock), 7 * lane);                      // normal, gap, shear
  EXPECT_EQ(sizeof(Full::StateBlock) - sizeof(NoRT::StateBlock), 8 * lane); // two rolling vectors, two twisting
}

}  // namespace
