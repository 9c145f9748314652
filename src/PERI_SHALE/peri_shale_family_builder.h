/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Building the bond families (once, before the first force call of the
   first run): the checks that the neighbor list can find every bond, the
   candidates of each particle from an occasional full list, in the
   canonical order (by the reference vector to the partner, independent of
   atom IDs, their order on a rank and the decomposition), periodic images
   of one partner dropped, and each candidate's verdict from the fixes that
   shape the families (PeriShaleFamilyShaper: pre-cracks, no-fail zones).
   The bond fix fills its rows from what this keeps, then has it log the
   families and warn of cracks that cut nothing or lie on a particle row.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_FAMILY_BUILDER_H
#define LMP_PERI_SHALE_FAMILY_BUILDER_H

#include "lmptype.h"
#include "pointers.h"

#include <cstddef>
#include <vector>

namespace PeriShale {
class EntryConstants;
class BondModel;
}    // namespace PeriShale

namespace LAMMPS_NS {

class PeriShaleFamilyShaper;

class PeriShaleFamilyBuilder : protected Pointers {
 public:
  explicit PeriShaleFamilyBuilder(class LAMMPS *lmp) : Pointers(lmp) {}

  struct Inputs {
    const PeriShale::BondModel *model = nullptr;    // which types form bonds
    double horizon = 0.0;                           // m
    double list_cutoff = 0.0;                       // the list's cutoff (m)
    const double *ref_prd = nullptr;                // the reference box's lengths
    bool contact = false;                           // the pair has contact (for the log)
  };
  // a candidate's verdict: a bond, a bond a pre-crack cut (not created;
  // counted in the damage or not), a bond a pre-crack keeps broken (an
  // entry broken from the start, which a fluid can fill)
  enum { BOND, CUT_COUNTED, CUT_IGNORED, CUT_BROKEN };
  // the checks and the list (built here); counts each particle's
  // candidates (every partner within the horizon, pre-cracks' cuts
  // included); returns the largest count on any rank (collective): the
  // rows' length. Nothing is kept per candidate: fill() goes over the list
  // again, so the build's peak of memory is the list and the rows
  int collect(class NeighList *list, const Inputs &in);
  // the size of the reference body (m; collective)
  double reference_extent() const;
  // after the rows are filled: the log of the families and pre-cracks, the
  // warnings of the crack fixes, an error when no bond exists (collective;
  // per rank: bond entries, their smallest count per particle, the
  // particles with bonds, the candidates cut)
  struct Totals {
    bigint entries = 0, particles = 0, cut = 0, kept = 0;    // kept: entries broken at the build
    int min_entries = 0;
  };
  // (the bond lists' memory is the bond fix's line, once their stiffnesses
  // are known)
  void report(const Totals &local, int maxpartner) const;
  // the bond fix's rows of the local particles, filled from the list's
  // candidates in canonical order with the pre-cracks' verdicts: per entry
  // the partner's atom ID and the reference length, per particle the entry
  // count, the family volume and its part that pre-cracks removed, and its
  // own ID; with `surface` (3 per particle) also the surface correction's
  // geometric moments over all the candidates (peri_shale_surface.h) and in
  // `full` whether a particle's candidates number `nfull`. Releases the
  // list's pages; returns this rank's totals
  struct Rows {
    int *npartner;
    int **link;
    PeriShale::EntryConstants *constants;    // the reference lengths
    double *vfamily, *vprecut;
    tagint *tag0;
    double *surface = nullptr;
    // the state-based model's weighted volume per particle, sum w xi^2 A_j
    // over all the candidates (pre-crack cuts included: a pre-crack is a
    // crack grown before the run), nullptr: none
    double *weighted = nullptr;
    char *full = nullptr;
    int nfull = 0;
    int dim = 3;
    double inv_thickness = 1.0;
  };
  Totals fill(const Rows &rows);

 private:
  Inputs in;
  class NeighList *nlist = nullptr;
  struct Candidate {
    double d[3];
    double r;
    tagint tag;
    int j;
  };
  // particle i's candidates into out, sorted (canonical false: unsorted,
  // duplicates kept, for a count where no partner can appear twice)
  void gather(int i, std::vector<Candidate> &out, bool canonical = true) const;
  // the fixes that cut bonds, in the order they were defined; per fix the
  // bonds it cut, the particles lying on its cracks and the smallest ID of
  // those (3 per fix)
  std::vector<const PeriShaleFamilyShaper *> cracks;
  std::vector<bigint> cut_by;
  void check_list(class NeighList *list) const;
  void check_displacement_room() const;
  void fill_row(const Rows &rows, int ii, const std::vector<Candidate> &row,
                const std::vector<int> &states, Totals &totals, int &nmin);
  // (counts: as cut_by, where the bond's cuts are counted)
  int verdict(const double *xi, const double *d, bigint *counts) const;
  void minimum_image(double *d) const;
};

}    // namespace LAMMPS_NS

#endif
