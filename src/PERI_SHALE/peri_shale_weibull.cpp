/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Weibull heterogeneity (see peri_shale_weibull.h).
------------------------------------------------------------------------- */

#include "peri_shale_weibull.h"

#include "peri_shale_numerics.h"

#include <cmath>
#include <cstring>

namespace PeriShale {

double hashed_uniform(std::int64_t seed, std::int64_t id, int stream)
{
  std::uint64_t h = splitmix64(static_cast<std::uint64_t>(seed));
  h = splitmix64(h ^ static_cast<std::uint64_t>(id));
  h = splitmix64(h ^ static_cast<std::uint64_t>(stream));
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

std::int64_t position_key(const double *x)
{
  std::uint64_t h = 0x2545f4914f6cdd1dULL;
  for (int d = 0; d < 3; d++) {
    const double v = x[d] + 0.0;    // (-0 and 0: one key)
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof(bits));
    h = splitmix64(h ^ bits);
  }
  return static_cast<std::int64_t>(h);
}

double weibull_factor(double shape, double u)
{
  return std::pow(-std::log1p(-u), 1.0 / shape) / std::tgamma(1.0 + 1.0 / shape);
}

double weibull_cdf(double shape, double x)
{
  if (!(x > 0.0)) return 0.0;
  return -std::expm1(-std::pow(x * std::tgamma(1.0 + 1.0 / shape), shape));
}

double weibull_ks_statistic(double shape, double *x, int n)
{
  std::sort(x, x + n);
  double d = 0.0;
  for (int i = 0; i < n; i++) {
    const double f = weibull_cdf(shape, x[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

}    // namespace PeriShale
