/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/strain/atom,ComputePeriShaleStrainAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_STRAIN_ATOM_H
#define LMP_COMPUTE_PERI_SHALE_STRAIN_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per-atom small strain from the peridynamic shape tensor of the intact
// bonds, and the linear-elastic stress of that strain (the particle's
// material, the pair's dimension model): 13 columns.
class ComputePeriShaleStrainAtom : public Compute {
 public:
  ComputePeriShaleStrainAtom(class LAMMPS *, int, char **);
  ~ComputePeriShaleStrainAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **values;
  class FixPeriShaleBonds *bonds;
  class PairPeriShale *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
