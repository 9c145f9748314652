/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_physics.h"

#include "math_const.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace PeriShale {

// LAMMPS's constants (a header of constants only: the physics stays free of
// LAMMPS classes and is unit-tested without them)
static constexpr double PI = LAMMPS_NS::MathConst::MY_PI;

bool parse_model(const std::string &word, Model &model)
{
  if (word == "plane_stress" || word == "pstress") {
    model = Model::PLANE_STRESS;
  } else if (word == "plane_strain" || word == "pstrain") {
    model = Model::PLANE_STRAIN;
  } else if (word == "3d") {
    model = Model::THREE_D;
  } else {
    return false;
  }
  return true;
}

bool parse_interlayer_rule(const std::string &word, InterlayerRule &rule)
{
  if (word == "min") {
    rule = InterlayerRule::MIN;
  } else if (word == "energy") {
    rule = InterlayerRule::ENERGY;
  } else if (word == "max") {
    rule = InterlayerRule::MAX;
  } else {
    return false;
  }
  return true;
}

const char *model_name(Model model)
{
  switch (model) {
    case Model::PLANE_STRESS:
      return "plane_stress";
    case Model::PLANE_STRAIN:
      return "plane_strain";
    case Model::THREE_D:
      return "3d";
  }
  return "unknown";
}

const char *interlayer_rule_name(InterlayerRule rule)
{
  switch (rule) {
    case InterlayerRule::MIN:
      return "min";
    case InterlayerRule::ENERGY:
      return "energy";
    case InterlayerRule::MAX:
      return "max";
  }
  return "unknown";
}

int model_dimension(Model model)
{
  return (model == Model::THREE_D) ? 3 : 2;
}

double poisson_ratio(Model model)
{
  return (model == Model::PLANE_STRESS) ? 1.0 / 3.0 : 0.25;
}

double conical_c0(Model model, double youngs_modulus, double delta)
{
  const double nu = poisson_ratio(model);
  const double d3 = delta * delta * delta;
  switch (model) {
    case Model::PLANE_STRESS:
      return 24.0 * youngs_modulus / (PI * d3 * (1.0 - nu));
    case Model::PLANE_STRAIN:
      return 24.0 * youngs_modulus / (PI * d3 * (1.0 + nu) * (1.0 - 2.0 * nu));
    case Model::THREE_D: {
      const double kappa = youngs_modulus / (3.0 * (1.0 - 2.0 * nu));
      return 90.0 * kappa / (PI * d3 * delta);
    }
  }
  return 0.0;
}

double critical_stretch(Model model, double youngs_modulus, double g0, double delta)
{
  // invert fracture_energy_of_bonds() for the calibrated c0
  const double c0 = conical_c0(model, youngs_modulus, delta);
  const double d4 = delta * delta * delta * delta;
  if (model == Model::THREE_D) return std::sqrt(60.0 * g0 / (PI * c0 * d4 * delta));
  return std::sqrt(20.0 * g0 / (c0 * d4));
}

double plane_critical_stretch(Model model, double c0, double g0, double delta)
{
  return std::sqrt(g0 / fracture_energy_of_bonds(model, c0, 1.0, delta));
}

double fracture_energy_from_toughness(Model model, double youngs_modulus, double kic)
{
  const double g = kic * kic / youngs_modulus;
  if (model == Model::PLANE_STRESS) return g;
  const double nu = poisson_ratio(model);
  return g * (1.0 - nu * nu);
}

double fracture_energy_of_bonds(Model model, double c0, double s0, double delta)
{
  const double d4 = delta * delta * delta * delta;
  if (model == Model::THREE_D) return PI * s0 * s0 * c0 * d4 * delta / 60.0;
  return s0 * s0 * c0 * d4 / 20.0;
}

double classical_isotropic_energy_density(Model model, double youngs_modulus, double s)
{
  const double nu = poisson_ratio(model);
  switch (model) {
    case Model::PLANE_STRESS:
      return youngs_modulus * s * s / (1.0 - nu);
    case Model::PLANE_STRAIN:
      return youngs_modulus * s * s / ((1.0 + nu) * (1.0 - 2.0 * nu));
    case Model::THREE_D: {
      const double kappa = youngs_modulus / (3.0 * (1.0 - 2.0 * nu));
      return 4.5 * kappa * s * s;
    }
  }
  return 0.0;
}

double pd_isotropic_energy_density(Model model, double c0, double delta, double s)
{
  // W = 1/2 int_H w dV with w = c(xi) s^2 xi / 2
  const double d3 = delta * delta * delta;
  if (model == Model::THREE_D) return PI * c0 * s * s * d3 * delta / 20.0;
  return PI * c0 * s * s * d3 / 24.0;
}

BondConstants bond_constants(Model model, const BondMaterial &mi, const BondMaterial &mj,
                             double delta, InterlayerRule rule)
{
  BondConstants b{};
  const double ci = conical_c0(model, mi.youngs_modulus, delta);
  const double cj = conical_c0(model, mj.youngs_modulus, delta);
  b.s0_i = critical_stretch(model, mi.youngs_modulus, mi.g0, delta);
  b.s0_j = critical_stretch(model, mj.youngs_modulus, mj.g0, delta);

  if (mi.youngs_modulus == mj.youngs_modulus && mi.g0 == mj.g0) {
    // inner-layer bond: one material, Eq. 5 and 7
    b.c0 = ci;
    b.c0_i = b.c0_j = 0.5 * ci;
    b.sc = b.s0_i;
    return b;
  }

  // two parallel bonds, each with half of its material's micro-modulus
  b.c0_i = 0.5 * ci;
  b.c0_j = 0.5 * cj;
  b.c0 = b.c0_i + b.c0_j;
  switch (rule) {
    case InterlayerRule::MIN:
      b.sc = std::min(b.s0_i, b.s0_j);
      break;
    case InterlayerRule::MAX:
      b.sc = std::max(b.s0_i, b.s0_j);
      break;
    case InterlayerRule::ENERGY: {
      const double ei = mi.youngs_modulus, ej = mj.youngs_modulus;
      b.sc = std::sqrt((ei * b.s0_i * b.s0_i + ej * b.s0_j * b.s0_j) / (ei + ej));
      break;
    }
  }
  return b;
}

double stable_time_step(double density, double stiffness_sum)
{
  if (stiffness_sum <= 0.0) return HUGE_VAL;
  return std::sqrt(2.0 * density / stiffness_sum);
}

double stable_time_step_directional(double density, const double *t6)
{
  Eigen::Matrix3d t;
  t << t6[0], t6[3], t6[4], t6[3], t6[1], t6[5], t6[4], t6[5], t6[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
  solver.computeDirect(t, Eigen::EigenvaluesOnly);
  const double lmax = solver.eigenvalues().maxCoeff();
  if (!(lmax > 0.0)) return HUGE_VAL;
  return std::sqrt(2.0 * density / lmax);
}

double velocity_verlet_limit(double lambda_max)
{
  if (!(lambda_max > 0.0)) return HUGE_VAL;
  return 2.0 / std::sqrt(lambda_max);
}

double tridiagonal_max_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta)
{
  const int n = static_cast<int>(alpha.size());
  if (n == 0) return 0.0;
  if (n == 1) return alpha[0];
  Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(alpha.data(), n);
  Eigen::VectorXd e = Eigen::Map<const Eigen::VectorXd>(beta.data(), n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(d, e, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();
}

int fixed_point_shift(double max_abs_term, double nterms)
{
  if (!(max_abs_term > 0.0) || !std::isfinite(max_abs_term)) return 0;
  // |term| < 2^e, n terms < 2^b: keep the sum below 2^62
  const int e = std::ilogb(max_abs_term) + 1;
  const int b = std::ilogb(std::max(nterms, 1.0)) + 2;
  return 62 - b - e;
}

long long to_fixed_point(double term, int shift)
{
  return std::llround(std::ldexp(term, shift));
}

double from_fixed_point(long long sum, int shift)
{
  return std::ldexp(static_cast<double>(sum), -shift);
}

double hash_uniform(unsigned long long key)
{
  unsigned long long z = key + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  // 53 random bits -> [0, 1) -> [-1, 1)
  return 2.0 * std::ldexp(static_cast<double>(z >> 11), -53) - 1.0;
}

double partial_volume_weight(double xi, double delta, double dx)
{
  const double h = 0.5 * dx;
  if (xi <= delta - h) return 1.0;
  if (xi >= delta + h) return 0.0;
  return (delta + h - xi) / dx;
}

std::vector<int> balanced_ranges(const int *w, int n, int nparts)
{
  std::vector<int> first(nparts + 1, n);
  first[0] = 0;
  double total = 0.0;
  for (int i = 0; i < n; i++) total += w[i] + 1.0;
  double sum = 0.0;
  int t = 1;
  for (int i = 0; i < n && t < nparts; i++) {
    while (t < nparts && sum >= total * t / nparts) first[t++] = i;
    sum += w[i] + 1.0;
  }
  return first;
}

double position_rounding(double scale)
{
  return 64.0 * std::numeric_limits<double>::epsilon() * scale;
}

}    // namespace PeriShale
