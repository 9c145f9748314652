/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(peri/shale/load,FixPeriShaleLoad);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_LOAD_H
#define LMP_FIX_PERI_SHALE_LOAD_H

#include "fix.h"
#include "peri_shale_family_shaper.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Boundary traction on a layer of particles, applied as a body force density
// T/L (L the layer thickness); a step in time (the paper's Fig. 6), with an
// optional start time, linear ramp, or equal-style variables.
class FixPeriShaleLoad : public Fix, public PeriShaleFamilyShaper {
 public:
  FixPeriShaleLoad(class LAMMPS *, int, char **);
  ~FixPeriShaleLoad() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void post_force_respa(int, int, int) override;
  void min_post_force(int) override;
  double compute_scalar() override;
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void post_run() override;

  // no-fail zone, per atom (only with nofail yes): marked once, from the
  // reference families, when they first exist; it then moves with the atoms
  // and is kept in restart files
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override { return 2; }
  int maxsize_restart() override { return 2; }
  double memory_usage() override;
  // zone flags of the local atoms, nullptr without a zone
  const int *zone_flags() const override { return nofail_flag ? zone : nullptr; }
  const char *shaper_id() const override { return id; }
  // mark the zone if it is not marked yet (at setup, families built)
  void mark_zone(class FixPeriShaleBonds *bonds) override;

 private:
  int ilevel_respa = 0;
  double tvalue[3];       // traction (Pa), constant components
  std::string tstr[3];    // or equal-style variable names
  int tvar[3];
  int pressure_flag;    // traction = -P n_face
  int face;             // 0..5 = xlo xhi ylo yhi zlo zhi, -1 none
  double t0, tramp;     // start time, ramp duration (s)
  double layer;         // loaded layer thickness (m); 0 = grid spacing
  double layer_used;
  int nofail_flag;
  int zone_marked;    // the zone has been marked (kept in restart files)
  int *zone;          // per atom: 1 inside the no-fail zone
  bigint detach_warned;

  double bnow[3], bprev[3];    // body force density at this and the previous step
  int have_prev;
  double work;         // J (J/m in 2d)
  double ftotal[4];    // Fx Fy Fz, energy; summed on all ranks
  double flocal[4];
  int force_flag;
  class PairPeriShale *pair;

  // the load's clock (start, ramp): t = clock_t0 + (step - clock_s0) dt,
  // anchored where dt last changed and kept in restart files, so that it
  // does not depend on how LAMMPS added up the times of earlier runs
  int clock_set;
  double clock_t0, clock_dt;
  bigint clock_s0;
  double clock();

  // the group's local atoms in increasing index (the loop of apply()),
  // found again at every set-up, when LAMMPS re-neighbored (atoms move, are
  // sorted or exchanged only then) or the atom count changed; every step
  // for a dynamic group
  std::vector<int> members;
  bigint members_ncalls = -1;
  int members_nlocal = -1;
  const std::vector<int> &group_members();

  double time_factor(double t) const;
  void current_traction(double *t);
  void apply(int vflag, bool accumulate_work);
  void check_boundary_layer();
};

}    // namespace LAMMPS_NS

#endif
#endif
