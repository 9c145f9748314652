/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_NOFAIL_H
#define LMP_PERI_SHALE_NOFAIL_H

#include "pointers.h"

namespace LAMMPS_NS {

// The no-fail flags of the bond fix: per local and ghost particle, 1 when
// its bonds never break. The local flags are the union of the zones of the
// fixes that shape the families (PeriShaleFamilyShaper::zone_flags(), e.g.
// fix peri/shale/load ... nofail yes), taken again at every re-neighboring;
// the ghosts' come by the bond fix's forward communication when some rank
// has a flag, and are 0 otherwise.
class PeriShaleNoFail : protected Pointers {
 public:
  explicit PeriShaleNoFail(class LAMMPS *lmp) : Pointers(lmp) {}
  ~PeriShaleNoFail() override;
  int *flags = nullptr;
  // some particle on some rank is flagged (after collect())
  int active = 0;
  // room for nmax atoms (new slots 0)
  void grow(int nmax);
  // the local flags from the zones; returns active (collective). The
  // caller communicates the ghosts' flags when it is set, else clear_ghosts()
  int collect();
  void clear_ghosts();
  double memory_usage() const { return static_cast<double>(nslots) * sizeof(int); }

 private:
  int nslots = 0;
};

}    // namespace LAMMPS_NS

#endif
