/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/crack/tips,ComputePeriShaleCrackTips);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_CRACK_TIPS_H
#define LMP_COMPUTE_PERI_SHALE_CRACK_TIPS_H

#include "compute.h"

namespace LAMMPS_NS {

// Cracks of a peri/shale body: particles of the group whose damage grown
// during the run exceeds a threshold, grouped into cracks; per crack its
// size, two tips and span (global array); global vector of totals.
class ComputePeriShaleCrackTips : public Compute {
 public:
  ComputePeriShaleCrackTips(class LAMMPS *, int, char **);
  ~ComputePeriShaleCrackTips() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;

 private:
  double threshold, link_user, link, branch_user, branch;
  double first_branch;    // time (s) a crack was first seen branched, -1 before
  int maxcracks;
  double **table;
  bigint last;
  class FixPeriShaleBonds *bonds;
  void find();
};

}    // namespace LAMMPS_NS

#endif
#endif
