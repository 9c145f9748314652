/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(peri/shale/timestep,FixPeriShaleTimestep);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_TIMESTEP_H
#define LMP_FIX_PERI_SHALE_TIMESTEP_H

#include "fix.h"

namespace LAMMPS_NS {

// Sets the time step to a safety factor times the stable time step of the
// peri/shale bonds (of the reference families, the same for every run of a
// simulation), at the setup of every run; reports dt_crit as a scalar.
class FixPeriShaleTimestep : public Fix {
 public:
  FixPeriShaleTimestep(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void init() override;
  double compute_scalar() override { return dtcrit; }
  double compute_vector(int) override;

  // called by the bond fix with the stable time step, before it checks dt
  void apply(double dt_crit);

 private:
  double safety;
  double dtcrit;
  double dt_set;    // the time step this fix set last (-1: none yet)
};

}    // namespace LAMMPS_NS

#endif
#endif
