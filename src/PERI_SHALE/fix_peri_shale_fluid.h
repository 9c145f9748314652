/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(peri/shale/fluid,FixPeriShaleFluid);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_FLUID_H
#define LMP_FIX_PERI_SHALE_FLUID_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS {

// Fluid pressure on the faces of the cracks connected to an injection point
// (hydraulic fracture). The wetted crack is the set of broken bonds whose
// two ends are wet; a particle is wet when it lies within the injection
// radius of the point (reference positions) and has a broken bond, or when
// one of its broken bonds leads to a wet particle: the fluid follows the
// bonds as they break. The crack volume, the forces and the calibration are
// in peri_shale_fluid.h. Two controls: the pressure (a constant or an
// equal-style variable), or the injection rate of an incompressible fluid
// without leak-off, for which the pressure is the multiplier that makes the
// crack volume after each step equal to the injected volume (as SHAKE's
// constraint forces).
class FixPeriShaleFluid : public Fix {
 public:
  FixPeriShaleFluid(class LAMMPS *, int, char **);
  ~FixPeriShaleFluid() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

 private:
  enum { PRESSURE, RATE };
  int mode;
  double xinj[3];         // injection point (m, reference positions)
  double radius;          // its reach (m; 0: one horizon)
  double value;           // pressure (Pa) or rate (m^3/s; m^2/s per unit thickness in 2d)
  std::string varname;    // or an equal-style variable
  int ivar = -1;
  class FixPeriShaleBonds *bonds = nullptr;
  double horizon = 0.0, inv_h = 1.0, reach = 0.0;
  double vbody = 0.0;    // the body's volume (m^3; m^2 in 2d), at each setup

  int *wet = nullptr;          // per atom (local + ghost): 1 wet
  double *ssum = nullptr;      // per atom: S = sum_j a_j |xi| of the reference family
  int comm_sums = 0;           // forward communication: wet only, or wet and S
  bigint sums_refresh = -1;    // the bond fix's refresh count S was computed at
  int nmax = 0;

  // the state (restart files): pressure now, the injected volume now and
  // after the next step, the crack volume and pressure of the last step (for
  // the work), the work, the step they belong to
  double pressure = 0.0, injected = 0.0, target = 0.0;
  int started = 0;         // the injection has started: the crack's volume then
  double volume0 = 0.0;    // (the fluid filled the crack as it was)
  double volume_prev = 0.0, pressure_prev = 0.0, work = 0.0;
  int have_prev = 0;
  bigint state_step = -1;
  // outputs of the last call
  double volume = 0.0, area = 0.0, energy = 0.0;
  bigint nwet = 0;

  void apply(bool dynamics, bool at_setup);
  void update_sums();
  void update_wet();
  int broken_partner(int i, int k) const;
  double reference_distance(int i, int j) const;
  double current_value();
};

}    // namespace LAMMPS_NS

#endif
#endif
