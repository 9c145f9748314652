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
class BondModel;
}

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
  // what the families keep of a candidate until the rows are allocated
  // (16 bytes: the build's peak memory is this array, about as large as
  // the bond lists)
  struct Kept {
    double r;
    int j;        // local index (owned or ghost) during the build
    int state;    // BOND or a pre-crack's verdict
  };
  // the checks, the list (built here, its pages released after), the
  // candidates; returns the largest number of bonds of a particle on any
  // rank (collective)
  int collect(class NeighList *list, const Inputs &in);
  // particle i's kept candidates, in canonical order
  std::size_t first(int i) const { return firsts[i]; }
  std::size_t count(int i) const { return counts[i]; }
  const Kept &kept(std::size_t m) const { return cands[m]; }
  // the size of the reference body (m; collective)
  double reference_extent() const;
  // after the rows are filled: the log of the families and pre-cracks, the
  // warnings of the crack fixes, an error when no bond exists (collective;
  // per rank: bond entries, their smallest count per particle, the
  // particles with bonds, the candidates cut, the bytes of the rows)
  struct Totals {
    bigint entries = 0, particles = 0, cut = 0, kept = 0;    // kept: entries broken at the build
    int min_entries = 0;
    double bytes = 0.0;
  };
  void report(const Totals &local, int maxpartner, std::size_t slot_bytes) const;
  // the bond fix's rows of the local particles, filled from the kept
  // candidates: per entry the partner's atom ID and the reference length,
  // per particle the entry count, the family volume and its part that
  // pre-cracks removed, and its own ID; returns this rank's totals (bytes
  // not set)
  struct Rows {
    int *npartner;
    int **link;
    double **r0;
    double *vfamily, *vprecut;
    tagint *tag0;
  };
  Totals fill(const Rows &rows) const;
  // the surface correction's geometric moments (peri_shale_surface.h) of
  // each local particle over all its candidates (pre-cracks' cuts
  // included), 3 per particle, and whether its candidates number `full`
  void surface_moments(int dim, double inv_thickness, int full, double *s,
                       std::vector<char> &is_full) const;
  // the candidates are done with
  void release();

 private:
  Inputs in;
  std::vector<Kept> cands;
  std::vector<std::size_t> firsts, counts;
  // the fixes that cut bonds, in the order they were defined; per fix the
  // bonds it cut, the particles lying on its cracks and the smallest ID of
  // those (3 per fix)
  std::vector<const PeriShaleFamilyShaper *> cracks;
  std::vector<bigint> cut_by;
  void check_list(class NeighList *list) const;
  void check_displacement_room() const;
  int verdict(const double *xi, const double *d);
  void minimum_image(double *d) const;
};

}    // namespace LAMMPS_NS

#endif
