/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Checks of the bond rows against the particles, run when LAMMPS
   re-neighbors after atoms were renumbered or changed between runs: the
   reference lengths against the reference positions, the types and the
   partner volumes against what the bonds were built with. Each stops the
   run with an error that names a particle; none changes a bond.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_CHECKS_H
#define LMP_PERI_SHALE_BOND_CHECKS_H

#include "lmptype.h"
#include "pointers.h"

namespace PeriShale {
class EntryConstants;
class BondModel;
}    // namespace PeriShale

namespace LAMMPS_NS {

// the bond fix's rows as the checks read them (links as local indices)
struct PeriShaleRowsView {
  const int *npartner = nullptr;
  int *const *link = nullptr;
  const PeriShale::EntryConstants *constants = nullptr;    // lengths and stiffnesses
  const double *vfamily = nullptr, *vprecut = nullptr;
  const int *nbroken = nullptr;
  const tagint *tag0 = nullptr;
  const PeriShale::BondModel *model = nullptr;
  const double *ref_prd = nullptr;    // the reference box's lengths
  tagint lost_partner = 0;            // a broken entry's tag that names no partner
};

class PeriShaleBondChecks : protected Pointers {
 public:
  explicit PeriShaleBondChecks(class LAMMPS *lmp) : Pointers(lmp) {}
  // (collective; an error naming a bond's particles)
  void consistency(const PeriShaleRowsView &v) const;
  void volumes(const PeriShaleRowsView &v) const;
  // after a run: the particles that have lost every bond (all ranks), and a
  // warning when there are more than `reported` (contact: the pair has
  // contact, for the message)
  bigint fragments(const PeriShaleRowsView &v, bigint reported, bool contact) const;

 private:
  bigint count_with_example(bigint bad, double *example, int n) const;
};

}    // namespace LAMMPS_NS

#endif
