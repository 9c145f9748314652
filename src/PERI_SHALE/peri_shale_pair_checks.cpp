/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The checks of pair peri/shale's input (see peri_shale_pair_checks.h).
------------------------------------------------------------------------- */

#include "peri_shale_pair_checks.h"

#include "fmt/format.h"

#include <cmath>

namespace PeriShale {

std::string horizon_spans_box(double delta, const double *prd, int dimension)
{
  double longest = 0.0;
  for (int d = 0; d < dimension; d++) longest = (longest > prd[d]) ? longest : prd[d];
  if (!(longest > 0.0 && delta >= longest)) return "";
  return fmt::format("Pair peri/shale: horizon {:.6g} m is as long as the whole box or longer (its "
                     "longest edge {:.6g} m); the horizon is a length in the units of the deck (m "
                     "with units si: 0.002 for 2 mm), a few particle spacings",
                     delta, longest);
}

std::string periodic_edge_too_short(double delta, const double *prd, const int *periodicity,
                                    int dimension)
{
  for (int d = 0; d < dimension; d++)
    if (periodicity[d] && prd[d] <= 2.0 * delta)
      return fmt::format("Pair style peri/shale: the periodic box length {} in {} must exceed "
                         "twice the horizon {}",
                         prd[d], "xyz"[d], delta);
  return "";
}

std::string type_without_material(const std::vector<char> &given, int ntypes)
{
  for (int i = 1; i <= ntypes; i++)
    if (!given[i])
      return fmt::format(
          "Pair peri/shale: type {} has no material: give it one (pair_coeff {} {} E "
          "value G0 value, or pair_coeff * * file name ... with a name per type), or "
          "NULL in pair_coeff * * file ... for particles without bonds",
          i, i, i);
  return "";
}

std::string coarse_horizon(double delta, double dx)
{
  const double m = delta / dx;
  if (!(m < MIN_HORIZON_RATIO * (1.0 - 1.0e-6))) return "";
  return fmt::format(
      "Pair style peri/shale: horizon {:.6g} m is m = {:.4g} particle spacings (dx = "
      "{:.6g} m); m must be at least {} (3 to 4 is usual): with fewer, most bonds sit "
      "near the horizon, where the conical micro-modulus vanishes, and the body is far "
      "softer than E",
      delta, m, dx, MIN_HORIZON_RATIO);
}

std::string implausible_inputs(const BondModel &model, const std::vector<Material> &materials,
                               const std::vector<int> &type_material)
{
  const int ntypes = model.ntypes();
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++) {
      if (!model.is_interface(i, j)) continue;
      const double g0 = model.interface_fracture_energy(i, j);
      const double e = model.interface_modulus(i, j);
      if (g0 < 1.0e-2 || g0 > 1.0e7)
        return fmt::format(
            "Pair style peri/shale, interface {}-{}: G0 = {} J/m^2 is outside 0.01 to "
            "1e7 J/m^2 (pair_style keyword check_units no accepts it)",
            i, j, g0);
      if (e > 0.0 && (e < 1.0e6 || e > 1.0e13))
        return fmt::format(
            "Pair style peri/shale, interface {}-{}: E = {} Pa is outside 1 MPa to 10 TPa "
            "(si units take E in Pa; pair_style keyword check_units no accepts it)",
            i, j, e);
    }
  for (int i = 1; i <= ntypes; i++) {
    if (type_material[i] < 0) continue;
    const std::string why = implausible_in_si(materials[type_material[i]]);
    if (!why.empty())
      return fmt::format("Pair style peri/shale, type {}: {} (pair_style keyword check_units no "
                         "accepts it)",
                         i, why);
  }
  return "";
}

DensityScan scan_densities(int n, const int *type, const double *rmass,
                           const std::vector<Material> &materials,
                           const std::vector<int> &type_material)
{
  DensityScan scan;
  for (int i = 0; i < n; i++) {
    if (type_material[type[i]] < 0) continue;
    const double rho = materials[type_material[type[i]]].density;
    if (rho > 0.0 && std::fabs(rmass[i] - rho) > 1.0e-6 * rho) {
      if (!scan.bad) {
        scan.type = type[i];
        scan.density = rmass[i];
      }
      scan.bad++;
    }
  }
  return scan;
}

std::string density_warning(int allbad, const DensityScan &scan,
                            const std::vector<Material> &materials,
                            const std::vector<int> &type_material)
{
  if (!scan.bad)
    return fmt::format("Pair peri/shale: {} particles have a density that differs from their "
                       "material's",
                       allbad);
  return fmt::format(
      "Pair peri/shale: {} particles have a density that differs from their "
      "material's (e.g. type {}: {} vs {} kg/m^3); set it with 'set type {} density'",
      allbad, scan.type, scan.density, materials[type_material[scan.type]].density, scan.type);
}

VolumeVerdict volume_verdict(double v, double dx, double thickness, int dimension)
{
  VolumeVerdict verdict;
  const double expect = (dimension == 2) ? dx * dx * thickness : dx * dx * dx;
  const double ratio = v / expect;
  const char *cell = (dimension == 2) ? " times the thickness" : "";
  if (ratio > 10.0 || ratio < 0.1)
    verdict.error =
        fmt::format("Pair peri/shale: mean particle volume {:.6g} m^3 is {:.3g} times the lattice "
                    "cell {:.6g} m^3 (spacing {:.6g} m{}); set the volume with 'set ... volume' "
                    "(dx^2 times the thickness in 2d, dx^3 in 3d)",
                    v, ratio, expect, dx, cell);
  else if (std::fabs(ratio - 1.0) > 0.01)
    verdict.warning = fmt::format("Pair peri/shale: mean particle volume {:.6g} m^3 differs from "
                                  "the lattice cell {:.6g} m^3 (spacing {:.6g} m{}); check 'set "
                                  "... volume'",
                                  v, expect, dx, cell);
  return verdict;
}

}    // namespace PeriShale
