// Compiled by nvcc as device code (when CUDA is available): proves the per-step kernels and the
// bond-property functions build for the GPU. Built, not run (no device is needed).
#include <thmc/bond.hpp>

namespace {

using Model = thmc::ContactModel<double, thmc::feature::all>;

__global__ void contact_step_kernel(const thmc::ContactParameters<double> params, Model::State* states,
                                    const thmc::PairKinematics<double>* kinematics, thmc::ContactForces<double>* forces,
                                    int n, double dt, long long step) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= n) return;
  const auto out = Model::step(params, states[c], kinematics[c], dt, step);
  states[c] = out.state;
  forces[c] = out.forces;
}

__global__ void environment_kernel(Model::State* states, const thmc::Environment<double>* env,
                                   const thmc::HydrateOptions<double> options, int n) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= n) return;
  const auto hydrate = thmc::unchecked::hydrate_properties(env[c], options);
  states[c] = Model::update_environment(states[c], hydrate);
}

__global__ void bond_kernel(const double* r1, const double* r2, const double* gap, double* out, int n) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c >= n) return;
  const auto k = thmc::unchecked::bond_stiffness(1e8, 0.32, r1[c], r2[c], gap[c], 0.9, 0.05);
  out[c] = k.normal + thmc::unchecked::hydrate_volume(r1[c], r2[c], gap[c], 0.9) +
           thmc::unchecked::equilibrium_pressure(278.0, 3.0);
}

__global__ void float_kernel(thmc::ContactModel<float>::State* s, const thmc::PairKinematics<float>* k, int n) {
  const int c = blockIdx.x * blockDim.x + threadIdx.x;
  if (c < n) s[c] = thmc::ContactModel<float>::step(thmc::ContactParameters<float>{}, s[c], k[c], 1e-8f, 0).state;
}

}  // namespace

// Host entry point so the object has a use of every kernel.
void thmc_cuda_launch_all(int n) {
  contact_step_kernel<<<1, 1>>>({}, nullptr, nullptr, nullptr, n, 1e-8, 0);
  environment_kernel<<<1, 1>>>(nullptr, nullptr, {}, n);
  bond_kernel<<<1, 1>>>(nullptr, nullptr, nullptr, nullptr, n);
  float_kernel<<<1, 1>>>(nullptr, nullptr, n);
}
