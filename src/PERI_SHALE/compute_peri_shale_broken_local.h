/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/broken/local,ComputePeriShaleBrokenLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_BROKEN_LOCAL_H
#define LMP_COMPUTE_PERI_SHALE_BROKEN_LOCAL_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

// The bonds of pair peri/shale that broke since the last invocation, one
// row each: the two atom IDs, the time, the midpoint, the stretch at which
// it broke, and 1 for a bond lost (stretched beyond the reach) rather than
// broken. For dump local (as BPM's fix store/local records broken bonds).
class ComputePeriShaleBrokenLocal : public Compute {
 public:
  ComputePeriShaleBrokenLocal(class LAMMPS *, int, char **);
  ~ComputePeriShaleBrokenLocal() override;
  void init() override;
  void setup() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  class FixPeriShaleBonds *bonds;
  std::vector<double> rows;
  std::vector<double *> rowp;
};

}    // namespace LAMMPS_NS

#endif
#endif
