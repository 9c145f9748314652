/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/damage/atom,ComputePeriShaleDamageAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_DAMAGE_ATOM_H
#define LMP_COMPUTE_PERI_SHALE_DAMAGE_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

// Per-atom damage phi = 1 - sum_intact V_j / sum_family V_j (and, as a second
// column, the number of intact bonds).
class ComputePeriShaleDamageAtom : public Compute {
 public:
  ComputePeriShaleDamageAtom(class LAMMPS *, int, char **);
  ~ComputePeriShaleDamageAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **values;
  class FixPeriShaleBonds *bonds;
};

}    // namespace LAMMPS_NS

#endif
#endif
