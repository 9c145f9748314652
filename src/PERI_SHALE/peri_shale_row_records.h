/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond fix's rows as records: the record of a row that moves to
   another rank (exchange) and of a row in a restart file are one layout:
   the entry count, the row fields with the record's flag
   (peri_shale_bond_store.h: TRAVELS or RESTART), the ID the lists know,
   the partner IDs (two to a double when tags are 32-bit), then the entry
   fields with the flag (an enabled OPTIONAL field such as the softening
   damage: one double per entry each); the reference lengths are computed
   again where the row arrives. Per-atom restart
   format 5 is that layout; formats 3 and 4 held each entry's ID and
   reference length (two doubles) in place of the partner IDs. The global
   restart state is peri_shale_family_record.h.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_ROW_RECORDS_H
#define LMP_PERI_SHALE_ROW_RECORDS_H

#include "peri_shale_bond_store.h"
#include "peri_shale_partner_links.h"

#include <string>

namespace LAMMPS_NS {

class PeriShaleRowRecords {
 public:
  // the per-atom restart format written (5)
  static constexpr int ATOM_FORMAT = 5;

  PeriShaleRowRecords(PeriShale::BondStore &store, PeriShalePartnerLinks &links) :
      store(store), links(links)
  {
  }
  // doubles of the record of a row of n entries (fields with flag)
  int size(int flag, int n) const;
  // row i into buf (links as IDs); returns the doubles written
  int pack(const PeriShaleLinkRows &rows, int i, int flag, double *buf) const;
  // row i from buf (the row's other fields cleared; links as IDs; format:
  // the per-atom format of the record); returns the doubles read
  int unpack(const PeriShaleLinkRows &rows, int i, int flag, const double *buf,
             int format = ATOM_FORMAT);
  // the entry count a record starts with
  static int entries(const double *buf) { return static_cast<int>(buf[0]); }
  // the names of the row fields with flag, in order (the restart record
  // names those of its per-atom data)
  std::string field_names(int flag) const;

 private:
  PeriShale::BondStore &store;
  PeriShalePartnerLinks &links;
};

}    // namespace LAMMPS_NS

#endif
