/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(peri/shale/energy,ComputePeriShaleEnergy);
// clang-format on
#else

#ifndef LMP_COMPUTE_PERI_SHALE_ENERGY_H
#define LMP_COMPUTE_PERI_SHALE_ENERGY_H

#include "compute.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Physical energy balance of a peri/shale body, in J (J per metre of
// thickness in 2D): kinetic, elastic, dissipated by broken bonds, work of
// external loads, and the balance kinetic + elastic + dissipated - work.
class ComputePeriShaleEnergy : public Compute {
 public:
  ComputePeriShaleEnergy(class LAMMPS *, int, char **);
  ~ComputePeriShaleEnergy() override;
  void init() override;
  double compute_scalar() override;
  void compute_vector() override;

 private:
  class FixPeriShaleBonds *bonds;
  class PairPeriShale *pair;
  std::vector<std::string> work_fix_ids;
};

}    // namespace LAMMPS_NS

#endif
#endif
