/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The physics of the package as small pure functions: micro-modulus and
   critical stretch calibration, the two-parallel-bond inter-layer rule,
   fracture energy from toughness, the stable time step. No LAMMPS header is
   needed here, so every formula is unit tested on its own and called from
   one place only. (Numerical helpers that are not physics: numerics.h.)
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PHYSICS_H
#define LMP_PERI_SHALE_PHYSICS_H

#include <string>
#include <vector>

namespace PeriShale {

// How a bond-based model is calibrated: which classical body it matches.
enum class Model { PLANE_STRESS, PLANE_STRAIN, THREE_D };

// When the two parallel bonds of an inter-layer bond break (together).
enum class InterlayerRule { MIN, ENERGY, MAX };

// keyword <-> enum; parse functions return false for an unknown word
bool parse_model(const std::string &word, Model &model);
bool parse_interlayer_rule(const std::string &word, InterlayerRule &rule);
const char *model_name(Model model);
const char *interlayer_rule_name(InterlayerRule rule);
// 2 for the plane models, 3 for THREE_D
int model_dimension(Model model);

// Poisson ratio implied by a bond-based model: 1/3 in plane stress, 1/4 otherwise.
double poisson_ratio(Model model);

// Peak micro-modulus c0 of the conical kernel c(xi) = c0 (1 - xi/delta).
// Units: Pa/m^3 (2D, per unit area of partner) or Pa/m^4 (3D).
double conical_c0(Model model, double youngs_modulus, double delta);

// Critical stretch s0 that makes the work to separate a body along a plane
// (line in 2D) equal the fracture energy G0 (J/m^2), for the conical kernel.
double critical_stretch(Model model, double youngs_modulus, double g0, double delta);

// Fracture energy (J/m^2) from the mode-I fracture toughness K_IC (Pa m^0.5):
// K^2/E in plane stress, K^2 (1 - nu^2)/E in plane strain and 3D.
double fracture_energy_from_toughness(Model model, double youngs_modulus, double kic);

// The inverse calibration identity: G0 that a given (c0, s0) represents.
// 2D: G0 = s0^2 c0 delta^4 / 20;  3D: G0 = pi s0^2 c0 delta^5 / 60.
double fracture_energy_of_bonds(Model model, double c0, double s0, double delta);

// Critical stretch that makes breaking every bond across a plane (a line in
// 2D) between two half-spaces take g0 (J/m^2), for bonds of peak
// micro-modulus c0 (the inverse of fracture_energy_of_bonds()). With the
// calibrated c0 of a material it is critical_stretch(); for a bedding plane
// (pair_coeff I J interface) c0 is the bond's and g0 the plane's.
double plane_critical_stretch(Model model, double c0, double g0, double delta);

// Classical strain-energy density under an isotropic stretch s, and the
// bond-based one for the conical kernel (exact integral over the horizon):
// the calibration sets them equal.
double classical_isotropic_energy_density(Model model, double youngs_modulus, double s);
double pd_isotropic_energy_density(Model model, double c0, double delta, double s);

// The conical shape 1 - xi/delta of the micro-modulus c(xi) = c0 (1 -
// xi/delta): the one place it is written (conical_kernel() and the bond
// model's micro-modulus use it).
inline double conical_shape(double xi, double delta)
{
  return 1.0 - xi / delta;
}

// Conical kernel value at reference bond length xi (0 outside the horizon).
inline double conical_kernel(double c0, double xi, double delta)
{
  return (xi < delta) ? c0 * conical_shape(xi, delta) : 0.0;
}

// Bond stretch from current and reference length.
inline double bond_stretch(double r, double r0)
{
  return (r - r0) / r0;
}

// Micro-potential of a bond: w = c(xi) s^2 xi / 2 (J per unit volume^2, or
// per unit area^2 in 2D).
inline double bond_energy(double c, double s, double xi)
{
  return 0.5 * c * s * s * xi;
}

// A material as the pair style uses it: E (Pa), G0 (J/m^2), the tensile
// strength (Pa) of the softening law (0: the paper's brittle law) and its
// heterogeneity.
struct BondMaterial {
  double youngs_modulus;
  double g0;
  double strength = 0.0;
  // Weibull shapes of the per-particle modulus and strength factors (0:
  // homogeneous)
  double weibull_modulus = 0.0, weibull_strength = 0.0;
  // Poisson's ratio of a linear peridynamic solid (lps true; else the
  // bond-based model's fixed ratio)
  bool lps = false;
  double poisson = 0.0;
};

// Constants of one bond between two materials (possibly the same).
//   c0         peak micro-modulus of the bond (for an inter-layer bond the sum
//              of the two parallel halves, i.e. the mean of the two c0)
//   c0_i/c0_j  peak micro-modulus of each parallel half (c0_i + c0_j = c0)
//   s0_i/s0_j  critical stretch of each material
//   sc         stretch at which the bond (both halves together) breaks
struct BondConstants {
  double c0;
  double c0_i, c0_j;
  double s0_i, s0_j;
  double sc;
};

// Inner-layer bond when the two materials are equal (bitwise identical
// parameters): exactly the single-material constants. Otherwise the
// two-parallel-bond inter-layer bond of the paper (Eq. 8, 9) with the
// breaking stretch chosen by the rule:
//   MIN     min(s0_i, s0_j)
//   ENERGY  sqrt((E_i s0_i^2 + E_j s0_j^2)/(E_i + E_j)): the pair's energy
//           equals the sum of the halves' critical energies
//   MAX     max(s0_i, s0_j)
// Symmetric in (i, j) to the last bit.
BondConstants bond_constants(Model model, const BondMaterial &mi, const BondMaterial &mj,
                             double delta, InterlayerRule rule);

// Critical time step of explicit velocity Verlet for one particle
// (Silling and Askari 2005): sqrt(2 rho / sum_j V_j c(xi_j)/xi_j), given the
// sum in the denominator (units 1/s^2 * kg/m^3).
double stable_time_step(double density, double stiffness_sum);

// A tighter bound of the same kind that uses the bonds' directions: with
// T = sum_j V_j c(xi_j)/xi_j e_j e_j^T (e_j the bond's unit vector; the
// symmetric 3x3 matrix given as xx, yy, zz, xy, xz, yz), every mode of the
// linearised bond network satisfies omega^2 <= max_i 2 lambda_max(T_i)/rho_i
// (from (e.(u_i - u_j))^2 <= 2 (e.u_i)^2 + 2 (e.u_j)^2), so velocity Verlet is
// stable below sqrt(2 rho / lambda_max(T)). Since lambda_max(T) <= trace(T),
// it is never below stable_time_step(); for isotropic families it is
// sqrt(2) (2d) or sqrt(3) (3d) times it.
double stable_time_step_directional(double density, const double *t6);

// The true stability limit of velocity Verlet on a linear network,
// 2 / omega_max, from the largest eigenvalue omega_max^2 (1/s^2) of its
// dynamical matrix; HUGE_VAL for a network without stiffness.
double velocity_verlet_limit(double lambda_max);

// Damage phi = 1 - (intact partner volume) / (reference family volume),
// 0 for a particle without a family.
inline double damage(double v_intact, double v_family)
{
  return (v_family > 0.0) ? 1.0 - v_intact / v_family : 0.0;
}

}    // namespace PeriShale

#endif
