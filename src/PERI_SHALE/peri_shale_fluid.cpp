/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Fluid pressure in cracks (see peri_shale_fluid.h).
------------------------------------------------------------------------- */

#include "peri_shale_fluid.h"

#include <cmath>

namespace PeriShale {

double fluid_area_factor(int dim, double delta)
{
  // per unit crack area: sum_(half family) a_j xi.n |xi| / sum a_j (xi.n)^2/|xi|;
  // 2d: (delta^4 / 2) / (pi delta^3 / 6) = 3 delta / pi;
  // 3d: (pi delta^5 / 5) / (pi delta^4 / 6) = 6 delta / 5
  return (dim == 2) ? M_PI / (3.0 * delta) : 5.0 / (6.0 * delta);
}

double fluid_volume_pressure(double target, double volume, double drift, double response)
{
  if (!(response > 0.0)) return 0.0;
  const double p = (target - volume - drift) / response;
  return (p > 0.0) ? p : 0.0;
}

double sneddon_crack_volume(double p, double a, double eprime)
{
  return 2.0 * M_PI * p * a * a / eprime;
}

double periodic_crack_volume(double p, double a, double b, double eprime)
{
  return -16.0 * p * b * b * std::log(std::cos(M_PI * a / (2.0 * b))) / (M_PI * eprime);
}

double critical_pressure(double kic, double a)
{
  return kic / std::sqrt(M_PI * a);
}

double kgd_half_length(double volume, double eprime, double kic)
{
  return std::pow(eprime * volume / (2.0 * std::sqrt(M_PI) * kic), 2.0 / 3.0);
}

double kgd_pressure(double volume, double eprime, double kic)
{
  return critical_pressure(kic, kgd_half_length(volume, eprime, kic));
}

}    // namespace PeriShale
