/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The contact candidates of pair peri/shale (keyword contact): per
   particle of the neighbor list, the partners within the contact reach
   plus the neighbor skin, with their contact distance, rebuilt whenever
   LAMMPS re-neighbors, so that the per-step loop (contact_loop() in
   pair_peri_shale_kernel.h) visits a few partners per particle instead of
   the whole horizon.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_CONTACT_H
#define LMP_PAIR_PERI_SHALE_CONTACT_H

#include "lmptype.h"
#include "pointers.h"

#include <vector>

namespace PeriShale {
class BondModel;
}

namespace LAMMPS_NS {

class FixPeriShaleBonds;

class PairPeriShaleContact : protected Pointers {
 public:
  explicit PairPeriShaleContact(class LAMMPS *lmp) : Pointers(lmp) {}
  // the candidates from the full neighbor list (a no-op between
  // re-neighborings): pairs of types that form bonds, closer than
  // 1.35 dx plus the skin; contact distance min(0.9 |x0_i - x0_j|, 1.35 dx)
  void update(class NeighList *list, const FixPeriShaleBonds *bonds,
              const PeriShale::BondModel &model, double dx);
  // entry ii's candidates are j[first[ii] .. first[ii + 1]], each with
  // its contact distance d and its entry k in the particle's bond row
  // when they were bonded at the last rebuild (-1 otherwise: no contact
  // while that bond is intact)
  std::vector<int> first, j;
  std::vector<double> d;
  std::vector<int> k;
  // the candidates without an intact bond at the last rebuild (indices
  // into j, in order: free[free_first[ii] .. free_first[ii + 1]]) and the
  // particle's number of broken entries then: while it is unchanged these
  // are all its candidates that can touch (bonds never heal)
  std::vector<int> free_first, free, nbroken;
  double memory_usage() const;

 private:
  bigint ncalls = -1;
};

}    // namespace LAMMPS_NS

#endif
