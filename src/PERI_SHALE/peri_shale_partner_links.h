/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The partner links of the bond rows: each entry names its partner by one
   int, the partner's local index while the run's lists are valid
   (refreshed whenever LAMMPS re-neighbors) and its atom ID otherwise
   (before atoms move: exchange, sorting, deletion, a rebuild of the
   ghosts); a broken entry holds the negated ID at all times. This class
   keeps which of the two the links are, turns them from one into the
   other, follows atom IDs that were renumbered, and packs the IDs for
   migration and restart files (two 32-bit IDs to a double).
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PARTNER_LINKS_H
#define LMP_PERI_SHALE_PARTNER_LINKS_H

#include "lmptype.h"
#include "pointers.h"

#include <functional>

namespace PeriShale {
class EntryConstants;
}

namespace LAMMPS_NS {

// the bond fix's rows as the links see them (valid until they change shape)
struct PeriShaleLinkRows {
  int *npartner = nullptr;
  int **link = nullptr;
  PeriShale::EntryConstants *constants = nullptr;    // the lengths
  tagint *tag0 = nullptr;    // per local and ghost atom: its ID as the lists know it
  int nrows = 0;
};

class PeriShalePartnerLinks : protected Pointers {
 public:
  explicit PeriShalePartnerLinks(class LAMMPS *lmp) : Pointers(lmp) {}

  int local = 0;    // intact links are local indices (else IDs)
  // reference lengths to restore (rows read from a restart file or
  // received from another rank carry the IDs only)
  int lengths_pending = 0;
  // since the last refresh: local atoms were moved (copied, exchanged,
  // created), the ghosts were rebuilt; the atom counts at that refresh
  // (LAMMPS clears the ghosts when it migrates atoms, e.g. in
  // displace_atoms, even if no atom moves to another rank)
  int atoms_moved = 0, ghosts_rebuilt = 0;
  int nlocal_refreshed = -1, nghost_refreshed = -1;
  bigint nrefresh = 0;    // refreshes so far (local indices change at each)
  bool counts_changed() const;

  // links as IDs (a no-op when they are)
  void to_tags(const PeriShaleLinkRows &r);
  // a local atom is copied, exchanged or created
  void atoms_move(const PeriShaleLinkRows &r)
  {
    to_tags(r);
    atoms_moved = 1;
    ghosts_rebuilt = 0;
  }
  // the local index of every intact partner (its closest image); one no
  // longer within reach of this rank becomes a broken entry: returns how
  // many were lost. The ghosts' tag0 become their atom IDs.
  bigint refresh(const PeriShaleLinkRows &r);
  // atom IDs changed since the links were written: translate them (IDs of
  // partners that are gone become lost_partner); forward_ids sends tag0 to
  // the ghosts. Returns the intact ends lost. (collective)
  bigint follow_renumbering(const PeriShaleLinkRows &r, tagint lost_partner,
                            const std::function<void()> &forward_ids);
  // the local indices for a reader outside the force loop, looked up again
  // if the ghosts were rebuilt since; an error naming `who` when atoms
  // moved without a rebuild or a partner is out of reach (collective)
  void for_reader(const PeriShaleLinkRows &r, const char *who);
  // the partner ID of an entry (negative when broken)
  tagint partner_tag(const PeriShaleLinkRows &r, int i, int k) const
  {
    const int v = r.link[i][k];
    return (v < 0 || !local) ? v : r.tag0[v];
  }
  // row i's partner IDs into buf / n of them from buf (which marks the
  // row's reference lengths as to be restored); doubles written / read
  int pack_ids(const PeriShaleLinkRows &r, int i, double *buf) const;
  int unpack_ids(const PeriShaleLinkRows &r, int i, int n, const double *buf);
  // doubles that hold n partner IDs
  static int id_words(int n);
  [[noreturn]] void not_local() const;
  void check_id_range(tagint t) const;
};

}    // namespace LAMMPS_NS

#endif
