/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The linear peridynamic solid (see peri_shale_lps.h).
------------------------------------------------------------------------- */

#include "peri_shale_lps.h"

#include "peri_shale_numerics.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace PeriShale {

namespace {
  constexpr double PI = 3.14159265358979323846;

  std::string num(double v)
  {
    char buf[32];
    snprintf(buf, sizeof(buf), "%.6g", v);
    return buf;
  }
}    // namespace

LpsModuli lps_moduli(Model model, double e, double nu)
{
  const int dim = model_dimension(model);
  const double upper = (model == Model::PLANE_STRESS) ? 1.0 : 0.5;
  if (!(e > 0.0))
    throw std::invalid_argument("the linear peridynamic solid needs E > 0, got " + num(e));
  if (!(nu > -1.0 && nu < upper))
    throw std::invalid_argument("Poisson's ratio " + num(nu) + " is outside (-1, " + num(upper) +
                                ") for model " + model_name(model));
  LpsModuli k;
  k.dim = dim;
  k.shear = e / (2.0 * (1.0 + nu));
  if (model == Model::THREE_D)
    k.bulk = e / (3.0 * (1.0 - 2.0 * nu));
  else if (model == Model::PLANE_STRAIN)
    k.bulk = e / (2.0 * (1.0 + nu) * (1.0 - 2.0 * nu));
  else
    k.bulk = e / (2.0 * (1.0 - nu));
  return k;
}

double lps_weighted_volume(int dim, double delta)
{
  return (dim == 2) ? PI * delta * delta * delta / 6.0 : PI * delta * delta * delta * delta / 5.0;
}

double lps_cap_fraction(int dim, double z, double delta)
{
  if (!(z < delta)) return 0.0;
  if (z <= 0.0) return 0.5;
  // xi = z + (delta - z) u^2 takes the square-root edge of the 2d cap's
  // angle at xi = z out of the integrand
  std::vector<double> t, w;
  gauss_legendre(48, 0.0, 1.0, t, w);
  double sum = 0.0;
  for (std::size_t k = 0; k < t.size(); k++) {
    const double u = t[k];
    const double xi = z + (delta - z) * u * u;
    const double dxi = 2.0 * (delta - z) * u;
    // w xi^2 = (1 - xi/delta) xi, times the measure of the cap's directions
    const double wx = conical_shape(xi, delta) * xi;
    const double cap = (dim == 2) ? 2.0 * acos(std::min(1.0, z / xi)) * xi
                                  : 2.0 * PI * (1.0 - z / xi) * xi * xi;
    sum += w[k] * wx * cap * dxi;
  }
  return sum / lps_weighted_volume(dim, delta);
}

double lps_cut_integral(const LpsModuli &k, double delta)
{
  const double d = k.dim;
  std::vector<double> t, w;
  gauss_legendre(64, 0.0, 1.0, t, w);
  double integral = 0.0;
  for (std::size_t q = 0; q < t.size(); q++) {
    const double f = lps_cap_fraction(k.dim, t[q] * delta, delta);
    integral += w[q] * (k.bulk * d * d * f * f + d * (d + 2.0) * k.shear * f * (1.0 - f));
  }
  return integral * delta;
}

double lps_critical_stretch(const LpsModuli &k, double g0, double delta)
{
  if (!(g0 > 0.0) || !(delta > 0.0))
    throw std::invalid_argument("the linear peridynamic solid's critical stretch needs G0 > 0 and "
                                "a horizon > 0, got " +
                                num(g0) + " and " + num(delta));
  return sqrt(g0 / lps_cut_integral(k, delta));
}

double lps_dilatation_coefficient(const LpsModuli &k)
{
  const double d = k.dim;
  return d * k.bulk - (d + 2.0) * k.shear;
}

double lps_energy_density_of_sums(const LpsModuli &k, double m, double p, double q, double r)
{
  const double d = k.dim;
  const double theta = d * q / m;
  // sum w e_dev^2 V = P - 2 theta Q / d + theta^2 R / d^2
  const double dev = p - 2.0 * theta * q / d + theta * theta * r / (d * d);
  return lps_energy_density(k, theta, m, dev);
}

}    // namespace PeriShale
