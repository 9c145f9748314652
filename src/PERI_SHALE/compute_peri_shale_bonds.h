/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/bonds,ComputePeriShaleBonds);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_BONDS_H
#define LMP_COMPUTE_PERI_SHALE_BONDS_H

#include "compute.h"

namespace LAMMPS_NS {

// Global bond counts of pair peri/shale: intact, broken, total, broken
// fraction, and bonds lost because a partner left the reach of its rank.
class ComputePeriShaleBonds : public Compute {
 public:
  ComputePeriShaleBonds(class LAMMPS *, int, char **);
  ~ComputePeriShaleBonds() override;
  void init() override;
  void compute_vector() override;

 private:
  class FixPeriShaleBonds *bonds;
};

}    // namespace LAMMPS_NS

#endif
#endif
