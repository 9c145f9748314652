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

#include <array>
#include <vector>

namespace LAMMPS_NS {

// Cracks of a peri/shale body: particles of the group whose damage grown
// during the run exceeds a threshold, grouped into cracks; per crack its
// size, two tips and span (global array); global vector of totals; every
// branch's tip with its speed (local array, on rank 0).
class ComputePeriShaleCrackTips : public Compute {
 public:
  ComputePeriShaleCrackTips(class LAMMPS *, int, char **);
  ~ComputePeriShaleCrackTips() override;
  void init() override;
  void compute_vector() override;
  void compute_array() override;
  void compute_local() override;
  double memory_usage() override;

 private:
  double threshold, link_user, link, branch_user, branch;
  double spur_user, spur, track_user, track;
  double tip_radius;         // a tip is the centroid of the front within this (one horizon)
  double first_branch;       // time (s) a crack was first seen branched, -1 before
  double first_third_tip;    // time (s) a crack first had a third tip, -1 before
  int maxcracks, maxtips;
  double **table;
  double **tiptable;    // local array (rank 0): one row per branch tip
  int ntips;
  // each tip's track: its positions at the evaluations within the speed
  // window (time, x, y, z; oldest first), matched from evaluation to
  // evaluation (rank 0)
  double window;
  std::vector<std::vector<std::array<double, 4>>> tracks;
  bigint last;
  class FixPeriShaleBonds *bonds;
  void find();
};

}    // namespace LAMMPS_NS

#endif
#endif
