/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The surface correction (see peri_shale_surface.h).
------------------------------------------------------------------------- */

#include "peri_shale_surface.h"

#include <algorithm>
#include <cmath>

namespace PeriShale {

void add_surface_moments(int dim, const double *d, double a, double delta, double *s)
{
  const double dz = (dim == 3) ? d[2] : 0.0;
  const double xi = sqrt(d[0] * d[0] + d[1] * d[1] + dz * dz);
  const double w = std::max(0.0, 1.0 - xi / delta) * xi * a;
  const double n[3] = {d[0] / xi, d[1] / xi, dz / xi};
  for (int k = 0; k < dim; k++) s[k] += w * n[k] * n[k] * n[k] * n[k];
}

void bulk_surface_moments(int dim, double delta, const LatticeSpec &spec, double *s)
{
  for (int k = 0; k < 3; k++) s[k] = 0.0;
  for (const auto &p : lattice_family(dim, spec.dx, delta))
    add_surface_moments(dim, p.data(), spec.cell, delta, s);
}

void surface_factors(int dim, const double *s, const double *bulk, bool full, double *g)
{
  for (int k = 0; k < 3; k++) g[k] = 1.0;
  if (full) return;
  for (int k = 0; k < dim; k++)
    if (s[k] > 0.0) g[k] = bulk[k] / s[k];
}

double surface_bond_factor(int dim, const double *gi, const double *gj, const double *d)
{
  bool ones = true;
  for (int k = 0; k < dim; k++) ones = ones && gi[k] == 1.0 && gj[k] == 1.0;
  if (ones) return 1.0;
  const double dz = (dim == 3) ? d[2] : 0.0;
  const double r2 = d[0] * d[0] + d[1] * d[1] + dz * dz;
  const double dd[3] = {d[0], d[1], dz};
  double sum = 0.0;
  for (int k = 0; k < dim; k++) {
    const double gbar = 0.5 * (gi[k] + gj[k]);
    sum += dd[k] * dd[k] / (r2 * gbar * gbar);
  }
  return 1.0 / sqrt(sum);
}

}    // namespace PeriShale
