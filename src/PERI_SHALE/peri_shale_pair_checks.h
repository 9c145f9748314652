/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   What pair peri/shale checks of its input at each init, as verdicts: an
   empty text when the input is fine, else the message the pair style
   stops (or warns) with. The pair style gathers the numbers (box, types,
   particle spacing and volumes, on every rank) and reports the verdict.
   Formatted with LAMMPS's copy of {fmt}, as the pair style's own messages
   are; no LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PAIR_CHECKS_H
#define LMP_PERI_SHALE_PAIR_CHECKS_H

#include "peri_shale_bond_model.h"
#include "peri_shale_material.h"

#include <string>
#include <vector>

namespace PeriShale {

// A horizon as long as the box's longest edge (prd: the edges) or longer:
// a slip of units (2 for 2 mm), named before LAMMPS's neighbor bins refuse
// it without a reason
std::string horizon_spans_box(double delta, const double *prd, int dimension);

// A periodic edge no longer than twice the horizon
std::string periodic_edge_too_short(double delta, const double *prd, const int *periodicity,
                                    int dimension);

// The first of the types 1..ntypes that pair_coeff left out (given[i] 0)
std::string type_without_material(const std::vector<char> &given, int ntypes);

// Fewer than MIN_HORIZON_RATIO particle spacings dx in the horizon
std::string coarse_horizon(double delta, double dx);

// Interfaces and materials far outside rock, glass, ceramics and metals in
// si units (most likely a unit slip, GPa for Pa): the first found, for
// the types 1..model.ntypes() (type_material[i]: the index of type i's
// material, -1 for NULL)
std::string implausible_inputs(const BondModel &model, const std::vector<Material> &materials,
                               const std::vector<int> &type_material);

// The particles 0..n-1 (their types and densities rmass) whose density
// differs from their material's by more than 1e-6 of it: how many, and
// the first one's type and density
struct DensityScan {
  int bad = 0;
  int type = 0;
  double density = 0.0;
};
DensityScan scan_densities(int n, const int *type, const double *rmass,
                           const std::vector<Material> &materials,
                           const std::vector<int> &type_material);
// The warning for allbad such particles on all ranks (scan: this rank's;
// it names an example when this rank has one)
std::string density_warning(int allbad, const DensityScan &scan,
                            const std::vector<Material> &materials,
                            const std::vector<int> &type_material);

// The mean particle volume v against the lattice cell of spacing dx (dx^3
// in 3d, dx^2 times the thickness in 2d): an error beyond a factor of 10
// (e.g. a forgotten "set ... volume", which leaves create_atoms' 1 m^3), a
// warning beyond 1 %
struct VolumeVerdict {
  std::string error;
  std::string warning;
};
VolumeVerdict volume_verdict(double v, double dx, double thickness, int dimension);

}    // namespace PeriShale

#endif
