// Reference DEM: generation, neighbour list, forces, integration, walls, time step.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "dem.hpp"

namespace dem {
namespace {

constexpr double pi = 3.14159265358979323846;

double& comp(Vec& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
double comp(const Vec& v, int a) { return a == 0 ? v.x : (a == 1 ? v.y : v.z); }
double sign(double v) { return v > 0 ? 1.0 : (v < 0 ? -1.0 : 0.0); }
double uniform(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }  // [0, 1), portable

// Local non-viscous damping: each component of F reduced by alpha |F| in the direction of motion.
Vec damped(const Vec& f, const Vec& v, double alpha) {
  return {f.x - alpha * std::fabs(f.x) * sign(v.x), f.y - alpha * std::fabs(f.y) * sign(v.y),
          f.z - alpha * std::fabs(f.z) * sign(v.z)};
}

std::uint64_t key(std::uint32_t i, std::uint32_t j) { return (std::uint64_t(i) << 32) | j; }

}  // namespace

// ---- sample generation: a loose random cloud in a tall box ----

void Simulation::generate() {
  const std::size_t n = std::size_t(cfg_.particles);
  std::mt19937_64 rng(std::uint64_t(cfg_.seed));
  std::vector<double> r(n);
  double vs = 0, rmax = 0;
  for (double& ri : r) {
    ri = cfg_.mean_radius * (1 + cfg_.radius_spread * (2 * uniform(rng) - 1));
    vs += 4.0 / 3.0 * pi * ri * ri * ri;
    rmax = std::max(rmax, ri);
  }
  std::sort(r.begin(), r.end(), std::greater<>());  // big ones first: easier to place
  // Width from the target void ratio at the final height aspect * width; the cloud is taller.
  const double width = std::cbrt(vs * (1 + cfg_.target_void_ratio) / cfg_.aspect);
  const double height = vs / (cfg_.initial_solid_fraction * width * width);
  // Random sequential placement without overlap, on a grid of cells 2 rmax wide.
  const double cell = 2 * rmax;
  const int nx = std::max(1, int(width / cell)), nz = std::max(1, int(height / cell));
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(nx) * nx * nz);
  auto cell_of = [&](const Vec& p, int& cx, int& cy, int& cz) {
    cx = std::min(nx - 1, int(p.x / width * nx));
    cy = std::min(nx - 1, int(p.y / width * nx));
    cz = std::min(nz - 1, int(p.z / height * nz));
  };
  std::vector<Vec> x;
  x.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      const Vec p{r[k] + (width - 2 * r[k]) * uniform(rng), r[k] + (width - 2 * r[k]) * uniform(rng),
                  r[k] + (height - 2 * r[k]) * uniform(rng)};
      int cx, cy, cz;
      cell_of(p, cx, cy, cz);
      bool free = true;
      for (int dz = -1; dz <= 1 && free; ++dz)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dx = -1; dx <= 1 && free; ++dx) {
            const int ax = cx + dx, ay = cy + dy, az = cz + dz;
            if (ax < 0 || ay < 0 || az < 0 || ax >= nx || ay >= nx || az >= nz) continue;
            for (std::uint32_t j : grid[(std::size_t(az) * nx + ay) * nx + ax]) {
              const Vec d = x[j] - p;
              const double s = r[j] + r[k];
              if (thmc::dot(d, d) < s * s) { free = false; break; }
            }
          }
      if (!free) continue;
      grid[(std::size_t(cz) * nx + cy) * nx + cx].push_back(std::uint32_t(k));
      x.push_back(p);
      placed = true;
    }
    if (!placed)
      throw config_error("config: key 'sample.initial_solid_fraction' = " + value_of(cfg_, "sample.initial_solid_fraction") +
                         ": too dense to place the spheres at random; lower it");
  }
  // Number the particles along a space-filling order (cells, z-major) so neighbours sit close in memory.
  std::vector<std::uint32_t> order(n);
  std::vector<std::uint64_t> rank(n);
  for (std::size_t k = 0; k < n; ++k) {
    int cx, cy, cz;
    cell_of(x[k], cx, cy, cz);
    rank[k] = (std::uint64_t((std::size_t(cz) * nx + cy) * nx + cx) << 32) | k;
    order[k] = std::uint32_t(k);
  }
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return rank[a] < rank[b]; });
  std::vector<Vec> xs(n);
  std::vector<double> rs(n);
  for (std::size_t k = 0; k < n; ++k) {
    xs[k] = x[order[k]];
    rs[k] = r[order[k]];
  }
  set_particles(xs, rs, Vec{0, 0, 0}, Vec{width, width, height});
}

void Simulation::set_particles(const std::vector<Vec>& x, const std::vector<double>& r, const Vec& lo,
                               const Vec& hi) {
  const std::size_t n = r.size();
  x_ = x;
  r_ = r;
  v_.assign(n, Vec{});
  w_.assign(n, Vec{});
  f_.assign(n, Vec{});
  fw_.assign(n, Vec{});
  t_.assign(n, Vec{});
  stress_share_.assign(n, 0.0);
  contacts_.clear();
  bonds_.clear();
  for (int a = 0; a < 3; ++a) {
    axes_[a] = Axis{};
    axes_[a].lo = comp(lo, a);
    axes_[a].hi = comp(hi, a);
    axes_[a].mode = WallMode::fixed;
  }
  set_masses();
  rebuild_neighbours(0);
  update_time_step();
}

void Simulation::set_masses() {
  const std::size_t n = r_.size();
  m_.resize(n);
  i_.resize(n);
  inv_m_.resize(n);
  inv_i_.resize(n);
  wall_k_.resize(n);
  contact_count_.assign(n, 0);
  bond_count_.assign(n, 0);
  solid_volume_ = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double vol = 4.0 / 3.0 * pi * r_[k] * r_[k] * r_[k];
    solid_volume_ += vol;
    m_[k] = cfg_.density_scaling * cfg_.density * vol;
    i_[k] = 0.4 * m_[k] * r_[k] * r_[k];
    inv_m_[k] = 1 / m_[k];
    inv_i_[k] = 1 / i_[k];
    // Frictionless wall: the normal spring of a contact with an equal sphere, 2 E_p r (Table 2).
    wall_k_[k] = 2 * params_.particle.youngs_modulus * r_[k];
  }
}

// ---- Verlet list from a linked-cell grid; states carried over by a merge on (i, j) ----

void Simulation::rebuild_neighbours(double extra_cutoff) {
  const std::size_t n = r_.size();
  const double skin = std::max(cfg_.skin * cfg_.mean_radius, extra_cutoff);
  const double rmax = n ? *std::max_element(r_.begin(), r_.end()) : 0;
  const double cell = 2 * rmax + skin;
  int nc[3];
  double origin[3];
  for (int a = 0; a < 3; ++a) {
    origin[a] = axes_[a].lo - rmax;
    nc[a] = std::max(1, int((axes_[a].hi - axes_[a].lo + 2 * rmax) / cell));
  }
  auto cell_index = [&](const Vec& p, int a) {
    const double l = (axes_[a].hi - axes_[a].lo + 2 * rmax);
    return std::clamp(int((comp(p, a) - origin[a]) / l * nc[a]), 0, nc[a] - 1);
  };
  const std::size_t cells = std::size_t(nc[0]) * nc[1] * nc[2];
  cell_start_.assign(cells + 1, 0);
  cell_items_.resize(n);
  std::vector<std::uint32_t> home(n);
  for (std::size_t k = 0; k < n; ++k) {
    home[k] = std::uint32_t((std::size_t(cell_index(x_[k], 2)) * nc[1] + cell_index(x_[k], 1)) * nc[0] +
                            cell_index(x_[k], 0));
    ++cell_start_[home[k] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_items_[fill[home[k]]++] = std::uint32_t(k);
  }

  scratch_.clear();
  std::size_t old = 0;
  std::vector<Contact> kept;  // intact bonds that left the cutoff: they stay listed
  for (std::uint32_t i = 0; i < n; ++i) {
    const int ci[3] = {cell_index(x_[i], 0), cell_index(x_[i], 1), cell_index(x_[i], 2)};
    buffer_.clear();
    for (int cz = std::max(0, ci[2] - 1); cz <= std::min(nc[2] - 1, ci[2] + 1); ++cz)
      for (int cy = std::max(0, ci[1] - 1); cy <= std::min(nc[1] - 1, ci[1] + 1); ++cy)
        for (int cx = std::max(0, ci[0] - 1); cx <= std::min(nc[0] - 1, ci[0] + 1); ++cx) {
          const std::size_t c = (std::size_t(cz) * nc[1] + cy) * nc[0] + cx;
          for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
            const std::uint32_t j = cell_items_[s];
            if (j <= i) continue;
            const Vec d = x_[j] - x_[i];
            const double cut = r_[i] + r_[j] + skin;
            if (thmc::dot(d, d) < cut * cut) buffer_.push_back(j);
          }
        }
    std::sort(buffer_.begin(), buffer_.end());
    for (std::uint32_t j : buffer_) {
      Contact c{i, j, -1, 0, State{}};
      const std::uint64_t k = key(i, j);
      for (; old < contacts_.size() && key(contacts_[old].i, contacts_[old].j) < k; ++old)
        if (Model::bonded(contacts_[old].state)) kept.push_back(contacts_[old]);
      if (old < contacts_.size() && key(contacts_[old].i, contacts_[old].j) == k) c = contacts_[old++];
      scratch_.push_back(c);
    }
  }
  for (; old < contacts_.size(); ++old)
    if (Model::bonded(contacts_[old].state)) kept.push_back(contacts_[old]);
  if (!kept.empty()) {
    scratch_.insert(scratch_.end(), kept.begin(), kept.end());
    std::sort(scratch_.begin(), scratch_.end(),
              [](const Contact& a, const Contact& b) { return key(a.i, a.j) < key(b.i, b.j); });
  }
  contacts_.swap(scratch_);
  x_ref_ = x_;
  max_disp2_ = 0;
  ++rebuilds_;
}

// ---- forces ----

void Simulation::compute_forces(bool measure) {
  if (measure) forces_impl<true>();
  else forces_impl<false>();
}

template <bool Measured>
void Simulation::forces_impl() {
  const std::size_t n = r_.size();
  std::fill(f_.begin(), f_.end(), Vec{});
  std::fill(fw_.begin(), fw_.end(), Vec{});
  std::fill(t_.begin(), t_.end(), Vec{});
  Measure m{};
  if constexpr (Measured) {
    std::fill(stress_share_.begin(), stress_share_.end(), 0.0);
    std::fill(contact_count_.begin(), contact_count_.end(), 0u);
    std::fill(bond_count_.begin(), bond_count_.end(), 0u);
  }
  // A contact's new state and forces into the sums. The contact still holds its state before the
  // step (bond_event compares the two).
  const auto finish = [&](Contact& c, const State& next, const thmc::ContactForces<double>& fc,
                          const thmc::EnergyIncrements<double>* energy) {
    const Vec d = x_[c.j] - x_[c.i];
    const double rs = r_[c.i] + r_[c.j];
    const bool touching = thmc::dot(d, d) < rs * rs;
    const thmc::BondEvent<double> event = thmc::bond_event<Model>(c.state, next);
    c.active = Model::bonded(c.state) || touching;  // a pair that just separated has had its history cleared
    c.state = next;
    if (event.broke) {
      Bond& b = bonds_[std::size_t(c.bond)];
      // A bond with no strength left (its site outside the stability field, L = 0) breaks at its
      // next step whatever its load: a mode of its own, not a side of the envelope.
      const bool no_strength = !(next.bond.compressive_resistance > 0);
      b.fate = no_strength ? Fate::stability() : Fate::broken_on(event.side);
      b.term = event.term;
      b.step = step_;
      b.normal_force = event.normal_force;
      if (no_strength) ++env_.broken_stability;
      else breakage_.add(event);
    }
    if (energy) energy_.tally.add(*energy);
    f_[c.i] += fc.force_i;
    f_[c.j] -= fc.force_i;
    t_[c.i] += fc.torque_i;
    t_[c.j] += fc.torque_j;
    if constexpr (Measured) {
      m.stress.add(fc, d);  // eq. 25, bond and grain parts
      const double work = -thmc::dot(fc.force_i, d);  // > 0 in compression
      stress_share_[c.i] += work * r_[c.i] / rs;
      stress_share_[c.j] += work * r_[c.j] / rs;
      m.contact_force += thmc::norm(fc.force_i);
      const bool mechanical = touching || Model::bonded(c.state);
      if (mechanical) {
        ++m.contacts;
        ++contact_count_[c.i];
        ++contact_count_[c.j];
      }
      if (Model::bonded(c.state)) {
        ++m.bonded;
        ++bond_count_[c.i];
        ++bond_count_[c.j];
      }
    }
  };
  if (cfg_.energy) step_contacts<EnergyModel>(finish);
  else step_contacts<Model>(finish);
  // Frictionless walls: a normal spring per touching wall, no torque.
  for (Axis& a : axes_) a.force_lo = a.force_hi = a.stiffness_lo = a.stiffness_hi = 0;
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) {
      Axis& ax = axes_[a];
      const double p = comp(x_[k], a);
      const double lo = p - r_[k] - ax.lo, hi = ax.hi - p - r_[k];
      if (lo < 0) {
        const double f = -wall_k_[k] * lo;
        comp(f_[k], a) += f;
        comp(fw_[k], a) += f;
        ax.force_lo += f;
        ax.stiffness_lo += wall_k_[k];
        if constexpr (Measured) stress_share_[k] += f * r_[k];
      }
      if (hi < 0) {
        const double f = -wall_k_[k] * hi;
        comp(f_[k], a) -= f;
        comp(fw_[k], a) -= f;
        ax.force_hi += f;
        ax.stiffness_hi += wall_k_[k];
        if constexpr (Measured) stress_share_[k] += f * r_[k];
      }
    }
  }
  if constexpr (Measured) {
    for (std::size_t k = 0; k < n; ++k) {
      m.unbalanced += thmc::norm(f_[k]);
      stress_share_[k] /= 3 * (4.0 / 3.0 * pi * r_[k] * r_[k] * r_[k]);
    }
    measure_ = m;
  }
}

// Every listed pair that needs the law through law L (Model, or EnergyModel with output.energy).
template <class Law, class Finish>
void Simulation::step_contacts(const Finish& finish) {
  const auto energy_of = [](const typename Law::Forces& f) -> const thmc::EnergyIncrements<double>* {
    if constexpr (Law::has_energy_budget) return &f.energy;
    (void)f;
    return nullptr;
  };
  // Pairs apart, unbonded and without history have no force and nothing to remember: skipped.
  const auto needs_law = [&](const Contact& c) {
    const Vec d = x_[c.j] - x_[c.i];
    const double rs = r_[c.i] + r_[c.j];
    return Model::bonded(c.state) || thmc::dot(d, d) < rs * rs || c.active;
  };
  if (!THMC_DEM_BATCH || cfg_.kernel == "scalar") {
    for (Contact& c : contacts_) {
      if (!needs_law(c)) continue;
      const thmc::PairKinematics<double> k{x_[c.i], x_[c.j], v_[c.i], v_[c.j], w_[c.i], w_[c.j], r_[c.i], r_[c.j]};
      const typename Law::StepResult res = Law::step(params_, c.state, k, dt_, step_);
      finish(c, res.state, res.forces, energy_of(res.forces));
    }
  }
#if THMC_DEM_BATCH
  else {  // the same contacts in the same order, W at a time (bit for bit the scalar results)
    using Pairs = BatcherOf<Law>;
    Pairs batcher(typename Pairs::Batch::Spheres{x_.data(), v_.data(), w_.data(), r_.data()}, dt_, step_);
    const auto sink = [&](const typename Pairs::Contact& b, const State& next, const typename Law::Forces& fc, bool) {
      finish(contacts_[b.tag], next, fc, energy_of(fc));
    };
    for (std::size_t n = 0; n < contacts_.size(); ++n) {
      const Contact& c = contacts_[n];
      if (needs_law(c)) batcher.add(params_, c.i, c.j, c.state, n, sink);
    }
    batcher.flush(sink);
  }
#endif
}

// ---- integration (leapfrog, local damping), walls, time step ----

void Simulation::integrate() {
  const double alpha = cfg_.damping, dt = dt_;
  double disp2 = max_disp2_;
  // The energy budget (section 16 of docs/physics.md): the walls' work on the spheres and what the
  // local damping takes, both over the step's centred displacement (v_(n-1/2) + v_(n+1/2)) dt / 2.
  double wall_work = 0, damping_loss = 0;
  const bool energy = cfg_.energy;
  for (std::size_t k = 0; k < r_.size(); ++k) {
    const Vec fd = damped(f_[k], v_[k], alpha), td = damped(t_[k], w_[k], alpha);
    const Vec v_old = v_[k], w_old = w_[k];
    v_[k] += fd * (dt * inv_m_[k]);
    w_[k] += td * (dt * inv_i_[k]);
    if (energy) {
      const Vec v_mid = (v_old + v_[k]) * (0.5 * dt), w_mid = (w_old + w_[k]) * (0.5 * dt);
      wall_work += thmc::dot(fw_[k], v_mid);
      damping_loss += thmc::dot(f_[k] - fd, v_mid) + thmc::dot(t_[k] - td, w_mid);
    }
    x_[k] += v_[k] * dt;
    const Vec u = x_[k] - x_ref_[k];
    disp2 = std::max(disp2, thmc::dot(u, u));
  }
  max_disp2_ = disp2;
  energy_.boundary_work += wall_work;
  energy_.local_damping += damping_loss;
}

double Simulation::wall_stress(int a) const {
  const Axis& ax = axes_[a];
  const double area = (axes_[(a + 1) % 3].hi - axes_[(a + 1) % 3].lo) * (axes_[(a + 2) % 3].hi - axes_[(a + 2) % 3].lo);
  return (ax.force_lo + ax.force_hi) / (2 * area);
}

void Simulation::move_walls() {
  for (int a = 0; a < 3; ++a) {
    Axis& ax = axes_[a];
    const double half = 0.5 * (ax.hi - ax.lo);
    if (ax.mode == WallMode::fixed) {
      ax.speed = 0;
    } else if (ax.mode == WallMode::strain_rate) {
      ax.speed = ax.target * half;
    } else {
      // Servo: move so that a share `gain` of the force error is corrected in one step, within a speed limit.
      const double area =
          (axes_[(a + 1) % 3].hi - axes_[(a + 1) % 3].lo) * (axes_[(a + 2) % 3].hi - axes_[(a + 2) % 3].lo);
      const double error = ax.target - wall_stress(a);  // > 0: too little stress, move in
      const double k = 0.5 * (ax.stiffness_lo + ax.stiffness_hi);
      const double vmax = ax.max_strain_rate * half;
      ax.speed = k > 0 ? std::clamp(cfg_.servo_gain * error * area / (k * dt_), -vmax, vmax) : (error > 0 ? vmax : -vmax);
    }
    ax.lo += ax.speed * dt_;
    ax.hi -= ax.speed * dt_;
  }
}

double Simulation::critical_time_step() const {
  // Per-particle bound over its contacts (touching or bonded) and walls, ParticleTimeStepBound.
  const std::size_t n = r_.size();
  std::vector<thmc::ParticleTimeStepBound<double>>& bound = bound_;
  bound.assign(n, thmc::ParticleTimeStepBound<double>{});
  auto body = [&](std::size_t k) { return thmc::BodyInertia<double>{m_[k], i_[k], r_[k]}; };
  for (const Contact& c : contacts_) {
    const Vec d = x_[c.j] - x_[c.i];
    const double gap = thmc::norm(d) - r_[c.i] - r_[c.j];
    if (gap >= 0 && !Model::bonded(c.state)) continue;
    const thmc::ContactStiffness<double> k = Model::stiffness(params_, c.state, r_[c.i], r_[c.j], gap);
    bound[c.i].add(k, body(c.i), body(c.j));
    bound[c.j].add(k, body(c.j), body(c.i));
  }
  const double inf = std::numeric_limits<double>::infinity();
  const thmc::BodyInertia<double> wall{inf, inf, 0};
  double dt = inf;
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < 3; ++a) {
      const double p = comp(x_[k], a);
      const int touching = (p - r_[k] < axes_[a].lo) + (p + r_[k] > axes_[a].hi);
      for (int t = 0; t < touching; ++t) bound[k].add({wall_k_[k], 0, 0, 0}, body(k), wall);
    }
    dt = std::min(dt, bound[k].critical_time_step());
  }
  // Before contacts exist: the bound of one particle contact between the two smallest spheres.
  const std::size_t s = std::size_t(std::min_element(r_.begin(), r_.end()) - r_.begin());
  const thmc::ParticleStiffness<double> p = thmc::particle_stiffness(params_.particle, r_[s], r_[s]);
  const double single = thmc::pair_critical_time_step({p.normal, p.shear, p.rolling, p.twisting}, body(s), body(s));
  return std::min(dt, single);
}

void Simulation::update_time_step() { dt_ = cfg_.time_step_safety * critical_time_step(); }

void Simulation::integrate_free(std::int64_t n) {
  const double half_skin = 0.5 * cfg_.skin * cfg_.mean_radius;
  for (std::int64_t k = 0; k < n; ++k) {
    if (max_disp2_ > half_skin * half_skin) rebuild_neighbours(0);
    compute_forces(false);
    integrate();
    time_ += dt_;
    ++step_;
  }
}

void Simulation::single_step(bool measure) {
  const double half_skin = 0.5 * cfg_.skin * cfg_.mean_radius;
  if (max_disp2_ > half_skin * half_skin) rebuild_neighbours(0);
  compute_forces(measure);
  if (measure) record_row();
  integrate();
  update_targets();
  move_walls();
  time_ += dt_;
  ++step_;
}

}  // namespace dem
