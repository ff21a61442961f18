// What single precision costs in accuracy (bench/README.md, "Single precision"):
//  1. the float contact law against the double one over the same loading history (a bonded,
//     overlapping pair sheared, rolled, pressed and turned rigidly, positions advanced by the
//     velocities as a host does): the largest force and torque difference relative to the largest
//     double force and torque of the history;
//  2. the energy of a free bonded pair vibrating in all four springs, integrated by leapfrog in
//     double and in float for 1e6 steps: the largest |E / E0 - 1|.
//   thmc_float_accuracy [steps]     (default 1000000 for part 2)
#include <thmc/bond.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

constexpr double pi = 3.14159265358979323846;
namespace f = thmc::feature;

template <class Real>
thmc::Vec3<Real> cast(const thmc::Vec3<double>& v) {
  return {Real(v.x), Real(v.y), Real(v.z)};
}

template <class Real>
thmc::PairKinematics<Real> cast(const thmc::PairKinematics<double>& k) {
  return {cast<Real>(k.position_i), cast<Real>(k.position_j), cast<Real>(k.velocity_i), cast<Real>(k.velocity_j),
          cast<Real>(k.angular_velocity_i), cast<Real>(k.angular_velocity_j), Real(k.radius_i), Real(k.radius_j)};
}

double norm_d(const thmc::Vec3<double>& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
template <class Real>
double diff(const thmc::Vec3<Real>& a, const thmc::Vec3<double>& b) {
  return norm_d({double(a.x) - b.x, double(a.y) - b.y, double(a.z) - b.z});
}

// 1. One history, both precisions on the same kinematics (rounded to float for the float law).
void loading_history() {
  using D = thmc::ContactModel<double, f::full>;
  using F = thmc::ContactModel<float, f::full>;
  const double r = 1e-4, dt = 1e-8, omega = 2e4;
  const thmc::BondProperties<double> bond{2e5, 1e-4, 10.0, 100.0, 9e-5};  // strong: stays intact
  D::State sd = D::create_bond(D::State{}, bond);
  F::State sf = F::create_bond(F::State{}, {2e5f, 1e-4f, 10.f, 100.f, 9e-5f});
  const thmc::ContactParameters<double> pd{};
  const thmc::ContactParameters<float> pf{};
  const thmc::Vec3<double> axis{0.6, 0, 0.8}, centre{1e-4, 0, 0};
  // Relative motion of j in the turning frame: pressed 2e-7 m into overlap, sheared 3e-7 m and back,
  // while j rolls; the whole pair turns at omega about `axis`.
  auto place = [&](double t, thmc::Vec3<double>& xi, thmc::Vec3<double>& xj) {
    const double s = std::sin(2 * pi * t / 2e-4);
    const thmc::Vec3<double> rel{2 * r - 1e-7 - 1e-7 * s, 3e-7 * s, 1.5e-7 * (1 - std::cos(2 * pi * t / 2e-4))};
    xi = centre + thmc::rotate_about(thmc::Vec3<double>{-1e-4, 0, 0} - centre, axis, omega * t);
    xj = centre + thmc::rotate_about(thmc::Vec3<double>{-1e-4, 0, 0} + rel - centre, axis, omega * t);
  };
  thmc::PairKinematics<double> k{};
  k.radius_i = k.radius_j = r;
  place(0, k.position_i, k.position_j);
  sd = D::step(pd, sd, k, 0.0, 0).state;
  sf = F::step(pf, sf, cast<float>(k), 0.0f, 0).state;
  double fmax = 0, tmax = 0, ferr = 0, terr = 0;
  const int steps = 40000;  // 4e-4 s: two cycles, 8 rad of rotation
  for (int n = 1; n <= steps; ++n) {
    thmc::Vec3<double> xi, xj;
    place(n * dt, xi, xj);
    k.velocity_i = (xi - k.position_i) * (1 / dt);  // v_(n-1/2), consistent with the positions
    k.velocity_j = (xj - k.position_j) * (1 / dt);
    k.position_i = xi;
    k.position_j = xj;
    k.angular_velocity_i = axis * omega;
    k.angular_velocity_j = axis * omega + thmc::Vec3<double>{0, 400 * std::cos(2 * pi * n * dt / 2e-4), 0};
    const auto rd = D::step(pd, sd, k, dt, n);
    const auto rf = F::step(pf, sf, cast<float>(k), float(dt), n);
    sd = rd.state;
    sf = rf.state;
    fmax = std::max(fmax, norm_d(rd.forces.force_i));
    tmax = std::max(tmax, norm_d(rd.forces.torque_i));
    ferr = std::max(ferr, diff(rf.forces.force_i, rd.forces.force_i));
    terr = std::max(terr, diff(rf.forces.torque_i, rd.forces.torque_i));
  }
  std::printf("loading history (%d steps, bonded + overlapping, 8 rad rigid turn): float - double: force %.2g, "
              "torque %.2g of the largest (%.3g N, %.3g N m); bonded at the end: %s / %s\n",
              steps, ferr / fmax, terr / tmax, fmax, tmax, D::bonded(sd) ? "yes" : "no", F::bonded(sf) ? "yes" : "no");
}

// 2. A free bonded pair in Real: the largest relative excursion of its energy over `steps`.
template <class Real>
double energy_drift(long steps) {
  using M = thmc::ContactModel<Real, f::full>;
  using V = thmc::Vec3<Real>;
  const Real r = Real(1e-4), rho = Real(2650);
  const Real mass = rho * Real(4.0 / 3.0 * pi) * r * r * r, inertia = Real(0.4) * mass * r * r;
  const thmc::BondProperties<Real> bond{Real(2e5), Real(1e-4), Real(10), Real(100), Real(9e-5)};
  const thmc::ContactParameters<Real> p{};
  typename M::State s = M::create_bond(typename M::State{}, bond);
  V xi{0, 0, 0}, xj{Real(2e-4 + 2e-6), 0, 0};
  V vi{}, vj{Real(1e-2), Real(5e-3), Real(-3e-3)}, wi{Real(20), Real(-10), 0}, wj{0, Real(15), Real(30)};
  const Real nu = p.bond.poisson_ratio;
  const Real ks = thmc::unchecked::bond_shear_stiffness(bond.normal_stiffness, nu);
  const Real kt = thmc::unchecked::bond_twisting_stiffness(bond.rolling_stiffness, nu);
  const auto dt_crit = thmc::pair_critical_time_step(M::stiffness(p, s, r, r, Real(2e-6)),
                                                     {mass, inertia, r + Real(1e-6)}, {mass, inertia, r + Real(1e-6)});
  const Real dt = Real(0.2) * dt_crit;
  auto energy = [&](const typename M::State& st, const V& a, const V& b, const V& c, const V& d) {
    const double kin = 0.5 * double(mass) * (double(thmc::dot(a, a)) + double(thmc::dot(b, b))) +
                       0.5 * double(inertia) * (double(thmc::dot(c, c)) + double(thmc::dot(d, d)));
    const double springs = double(st.bond_normal_force) * st.bond_normal_force / (2 * double(bond.normal_stiffness)) +
                           double(thmc::dot(st.bond_shear_force, st.bond_shear_force)) / (2 * double(ks)) +
                           double(thmc::dot(st.bond_rolling_moment, st.bond_rolling_moment)) /
                               (2 * double(bond.rolling_stiffness)) +
                           double(st.bond_twisting_moment) * st.bond_twisting_moment / (2 * double(kt));
    return kin + springs;
  };
  thmc::PairKinematics<Real> k{xi, xj, vi, vj, wi, wj, r, r};
  auto res = M::step(p, s, k, Real(0), 0);
  s = res.state;
  const double e0 = energy(s, vi, vj, wi, wj);
  double worst = 0;
  for (long n = 1; n <= steps; ++n) {
    // Leapfrog: v_(n+1/2) = v_(n-1/2) + a_n dt, x_(n+1) = x_n + v_(n+1/2) dt; energy with the
    // velocities averaged to the step.
    const V ai = res.forces.force_i * (1 / mass), aj = res.forces.force_i * (-1 / mass);
    const V bi = res.forces.torque_i * (1 / inertia), bj = res.forces.torque_j * (1 / inertia);
    const V vi_old = vi, vj_old = vj, wi_old = wi, wj_old = wj;
    vi += ai * dt;
    vj += aj * dt;
    wi += bi * dt;
    wj += bj * dt;
    if (n > 1) {
      const double e = energy(s, (vi + vi_old) * Real(0.5), (vj + vj_old) * Real(0.5), (wi + wi_old) * Real(0.5),
                              (wj + wj_old) * Real(0.5));
      worst = std::max(worst, std::fabs(e / e0 - 1));
    }
    xi += vi * dt;
    xj += vj * dt;
    k = {xi, xj, vi, vj, wi, wj, r, r};
    res = M::step(p, s, k, dt, n);
    s = res.state;
    if (!M::bonded(s)) return -1;
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000;
  loading_history();
  const double ed = energy_drift<double>(steps), ef = energy_drift<float>(steps);
  std::printf("free bonded pair, leapfrog at 0.2 of the critical step, %ld steps: max |E/E0 - 1| double %.2g, "
              "float %.2g%s\n", steps, ed, ef, (ed < 0 || ef < 0) ? " (a bond broke)" : "");
  return 0;
}
