/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Heterogeneous rock: per-particle factors of the Young's modulus and of
   the strength drawn from Weibull distributions, as rock-fracture codes
   draw their elements' properties (Tang 1997, Int. J. Rock Mech. Min. Sci.
   34, the RFPA code; Weibull 1951, J. Appl. Mech. 18), here from a seed and
   the particle's reference position by a counter-based hash (the same
   number on any rank count, thread count or decomposition: LAMMPS's atom
   IDs are not, create_atoms numbers the particles rank by rank; drawn
   once, when the bonds are built, and kept with the particle: the same
   after restarts and renumbering). A factor's distribution is Weibull with shape k and mean 1
   (scale 1 / Gamma(1 + 1/k)): the material's value is the mean. A bond
   takes the mean of its two ends' modulus factors (its two halves act in
   parallel, as the paper's inter-layer bond) and the smaller of their
   strength factors (the weaker end fails). No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_WEIBULL_H
#define LMP_PERI_SHALE_WEIBULL_H

#include <algorithm>
#include <cstdint>

namespace PeriShale {

// a uniform number in (0, 1) from (seed, id, stream): splitmix64 of the
// three, its top 53 bits, offset by half a unit (never 0 or 1)
double hashed_uniform(std::int64_t seed, std::int64_t id, int stream);

// the Weibull variate of shape k > 0 and mean 1 at the uniform u:
// (-ln(1 - u))^(1/k) / Gamma(1 + 1/k)
double weibull_factor(double shape, double u);

// its distribution function P(X <= x) = 1 - exp(-(x Gamma(1 + 1/k))^k)
double weibull_cdf(double shape, double x);

// the key of a reference position (its three coordinates' bits, -0 as 0)
std::int64_t position_key(const double *x);

// the streams: a particle's modulus factor and its strength factor
constexpr int WEIBULL_MODULUS = 1, WEIBULL_STRENGTH = 2;

// a bond's factors from its two ends' (symmetric to the last bit)
inline double bond_modulus_factor(double wi, double wj)
{
  return 0.5 * (wi + wj);
}
inline double bond_strength_factor(double wi, double wj)
{
  return std::min(wi, wj);
}

// the Kolmogorov-Smirnov statistic of a sample against weibull_cdf (sorts
// the sample)
double weibull_ks_statistic(double shape, double *x, int n);

}    // namespace PeriShale

#endif
