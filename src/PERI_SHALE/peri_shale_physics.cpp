/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_physics.h"

#include "math_const.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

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

}    // namespace PeriShale
