/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The linear peridynamic solid (LPS; Silling, Epton, Weckner, Xu and
   Askari, J. Elasticity 88 (2007) 151-184) in d = 2 or 3 dimensions, as
   small pure functions: the state-based model that frees Poisson's ratio
   from the bond-based value (1/3 in plane stress, 1/4 in plane strain and
   3d). For a particle with family bonds xi (reference length), extension
   e = |Y| - |xi| and influence function w(xi):

     weighted volume   m     = sum_j w xi^2 V_j
     dilatation        theta = (d / m) sum_j w xi e V_j
     force state       t     = d K theta w xi / m + d (d + 2) mu w e_dev / m,
                       e_dev = e - theta xi / d

   with K the body's d-dimensional bulk modulus (3d: E / (3 (1 - 2 nu));
   plane strain: E / (2 (1 + nu)(1 - 2 nu)); plane stress: E / (2 (1 -
   nu))) and mu = E / (2 (1 + nu)); the pair force of a bond is t_ij +
   t_ji along it. It is the strain energy W = K theta^2 / 2 + (beta / 2)
   sum w e_dev^2 V with beta = d (d + 2) mu / m, which under a small
   homogeneous strain is the classical K tr(eps)^2 / 2 + mu eps_dev :
   eps_dev (the derivation, in the package's words, on the pair style's
   page; the 2d constants are Le, Silling and Bobaru's, Int. J. Numer.
   Meth. Engng 98 (2014) 547-561, written for the in-plane bulk modulus).

   The influence function is w = (1 - xi/delta) / xi: then at the bond-
   based Poisson ratio (d K = (d + 2) mu) the dilatation terms cancel and
   the model is the paper's conical bond-based one, c(xi) = 2 d (d + 2) mu
   (1 - xi/delta) / m, exactly (the same c0 in the continuum).

   The critical stretch from G0 (all bonds across a plane at the stretch
   s_c, the others at rest, as the bond-based calibration assumes): a
   particle at distance z from the plane has the part f(z) of its weighted
   volume across it, dilatation d s_c f and energy density
     W(z) = s_c^2 [ K d^2 f^2 / 2 + d (d + 2) mu f (1 - f) / 2 ],
   and G0 = 2 int_0^delta W(z) dz gives s_c; at the bond-based Poisson
   ratio it is the paper's s_c. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_LPS_H
#define LMP_PERI_SHALE_LPS_H

#include "peri_shale_physics.h"

namespace PeriShale {

// The moduli of an LPS body: its dimension, d-dimensional bulk modulus K
// and shear modulus mu (Pa). Throws std::invalid_argument for E <= 0 or a
// Poisson ratio outside (-1, 1/2) (3d, plane strain) or (-1, 1) (plane stress).
struct LpsModuli {
  int dim = 3;
  double bulk = 0.0;
  double shear = 0.0;
};
LpsModuli lps_moduli(Model model, double youngs_modulus, double poisson);

// The influence function w(xi) = (1 - xi/delta) / xi
inline double lps_influence(double xi, double delta)
{
  return conical_shape(xi, delta) / xi;
}

// The continuum's weighted volume of a full family: int w xi^2 dV =
// pi delta^3 / 6 (2d, per unit area of partners) or pi delta^4 / 5 (3d)
double lps_weighted_volume(int dim, double delta);

// The scalar force state of one bond, per unit volume (3d) or area (2d) of
// both ends: t = d K theta w xi / m + d (d + 2) mu w (e - theta xi / d) / m
inline double lps_force_state(const LpsModuli &k, double theta, double m, double w, double xi,
                              double e)
{
  const double d = k.dim;
  return (d * k.bulk * theta * w * xi + d * (d + 2.0) * k.shear * w * (e - theta * xi / d)) / m;
}

// A particle's strain energy density from its dilatation and the sum
// sum_j w e_dev^2 V_j: K theta^2 / 2 + d (d + 2) mu / (2 m) sum
inline double lps_energy_density(const LpsModuli &k, double theta, double m, double dev_sum)
{
  const double d = k.dim;
  return 0.5 * k.bulk * theta * theta + 0.5 * d * (d + 2.0) * k.shear / m * dev_sum;
}

// The part of a full family's weighted volume across a plane at distance z
// (0 <= z <= delta) from the particle, in the continuum
double lps_cap_fraction(int dim, double z, double delta);

// The cut integral I = int_0^delta [K d^2 f^2 + d (d + 2) mu f (1 - f)] dz
// (Pa m): breaking every bond across a plane at the stretch s costs s^2 I
// per unit area of the plane. Linear in K and mu: between two materials
// (each half-space its own) it is the mean of the two.
double lps_cut_integral(const LpsModuli &k, double delta);

// The critical stretch for the fracture energy g0 (J/m^2) of a body of
// moduli k and horizon delta (the derivation above): sqrt(g0 / I)
double lps_critical_stretch(const LpsModuli &k, double g0, double delta);

// The force state split as t = d (d + 2) mu w e / m + beta theta w xi / m:
// beta = d K - (d + 2) mu, 0 at the bond-based Poisson ratio
double lps_dilatation_coefficient(const LpsModuli &k);

// A particle's energy density from its family sums over the intact bonds:
// P = sum w e^2 V, Q = sum w xi e V (theta = d Q / m) and R = sum w xi^2 V
// (R = m while no bond has broken): the energy of lps_energy_density with
// sum w e_dev^2 V = P - 2 theta Q / d + theta^2 R / d^2
double lps_energy_density_of_sums(const LpsModuli &k, double m, double p, double q, double r);

}    // namespace PeriShale

#endif
