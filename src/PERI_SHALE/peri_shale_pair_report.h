/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The lines of pair peri/shale's log that name the constants in use: its
   settings, per type (its material, c0 and breaking stretch, a ply's
   model stiffness) and per pair of types (an interface, an inter-layer
   bond). Built from the settings, the calibrated bond model, the
   materials and the type map; the pair style logs the text. Formatted with LAMMPS's copy of {fmt}, as the pair
   style's own lines are; no LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PAIR_REPORT_H
#define LMP_PERI_SHALE_PAIR_REPORT_H

#include "peri_shale_bond_model.h"
#include "peri_shale_material.h"
#include "peri_shale_pair_input.h"

#include <string>
#include <vector>

namespace PeriShale {

// The first lines: the settings in a box of `dimension` (thickness: the
// 2d thickness in use), the instruction sets of the bond rows and blocks
// (named when the blocks are on) and, with a particle spacing dx > 0
// (from dx_source), the horizon in spacings
std::string pair_settings_report(const PairSettings &s, int dimension, double thickness,
                                 const std::string &rows_isa, const std::string &blocks_isa,
                                 double dx, const std::string &dx_source);

// The per-type and per-pair lines (each ending in a newline) for the types
// 1..model.ntypes() of a model calibrated with `rule`; type_material[i]:
// the index into materials of type i's material, -1 for a NULL type.
std::string pair_type_report(const BondModel &model, InterlayerRule rule,
                             const std::vector<Material> &materials,
                             const std::vector<int> &type_material);

// With calibrate lattice, the line of type t's correction (t = 0: the one
// the isotropic types share): the continuum calibration's stiffness and
// cut-energy errors on the lattice and what is left after it; empty
// without
std::string lattice_report(const BondModel &model, int t, const char *indent);

}    // namespace PeriShale

#endif
