/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(peri/shale/adr,FixPeriShaleADR);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_ADR_H
#define LMP_FIX_PERI_SHALE_ADR_H

#include "fix.h"

namespace LAMMPS_NS {

// Adaptive dynamic relaxation of pair peri/shale bodies (peri_shale_adr.h):
// integrates the group in place of fix nve with a fictitious density that
// makes the time step stable and the damping of the body's current lowest
// mode, so that a run reaches the static equilibrium of its loads; bonds
// break as in a dynamic run. Quasi-static lab tests: load in small steps
// (fix move of platens, a ramped load) and relax.
class FixPeriShaleADR : public Fix {
 public:
  FixPeriShaleADR(class LAMMPS *, int, char **);
  ~FixPeriShaleADR() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  double compute_scalar() override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return 4; }
  int maxsize_restart() override { return 4; }
  double memory_usage() override;

 private:
  double safety;
  double dtv = 0.0;                // the time step
  double dtref = 0.0;              // the bonds' reference stable time step
  double damping = 0.0;            // c of the last step (1/s)
  double rms = 0.0, fmax = 0.0;    // the group's force density now (N/m^3)
  int have_before = 0;             // aprev holds the last step's accelerations
  double **aprev = nullptr;        // per atom: force / fictitious density, last step
  class FixPeriShaleBonds *bonds = nullptr;
  double lambda(int i) const;
  void residual();
};

}    // namespace LAMMPS_NS

#endif
#endif
