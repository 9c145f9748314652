/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Particle positions as the bond fix watches them:
   - kept across LAMMPS's rounding of them: balance and fix balance with
     the shift style convert every position to a box fraction and back,
     which moves particles by an ulp. The bond fix keeps the positions at
     the end of each run (and at each step's post_integrate while a fix
     balance exists) in a field of its rows, which travels with the atoms,
     and they are put back at the next re-neighboring where the difference
     is no more than that rounding;
   - against a blow-up: a particle farther from its reference position
     than a number of body sizes stops the run.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_POSITIONS_H
#define LMP_PERI_SHALE_POSITIONS_H

#include "lmptype.h"
#include "pointers.h"

namespace LAMMPS_NS {

class PeriShalePositions : protected Pointers {
 public:
  explicit PeriShalePositions(class LAMMPS *lmp) : Pointers(lmp) {}
  // xkeep holds the positions of every local atom (until the next step
  // moves them)
  int kept = 0;
  // a fix balance exists: keep them at every step
  int keep_each_step = 0;
  // the local atoms' positions into xkeep (a row per local atom)
  void keep(double *const *xkeep);
  // put back those that differ by LAMMPS's rounding only; at the setup of
  // a run with the bonds built, log what really moved since. Returns the
  // positions put back on all ranks (collective)
  bigint restore(double *const *xkeep, bool at_setup, bool built);
  // an error naming the particle when one is farther than factor x size
  // from its reference position (factor 0: never; collective)
  void check_runaway(double factor, double size) const;
};

}    // namespace LAMMPS_NS

#endif
