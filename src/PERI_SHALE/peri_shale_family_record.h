/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The global restart state of the bond families (the bond fix's), to and
   from the package's tagged record (peri_shale_record.h), and from the
   lists of numbers of formats 3 to 5 before it. The per-atom data has its
   own format number (5: the entry count, the row fields named, the ID,
   the partner IDs), kept in the record with the row fields' names, so a
   file whose per-atom data this version cannot read is an error, not a
   misread. No LAMMPS header: unit tested on its own.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_FAMILY_RECORD_H
#define LMP_PERI_SHALE_FAMILY_RECORD_H

#include <cstddef>
#include <cstdint>
#include <string>

namespace PeriShale {

struct FamilyState {
  int built = 0;                          // the families exist
  int row_width = 0;                      // entries per row (the longest family)
  double dissipated = 0.0;                // energy dissipated by broken bonds (J; J/m in 2d)
  std::int64_t lost = 0;                  // bonds lost (partner out of reach)
  double ref_prd[3] = {0.0, 0.0, 0.0};    // the reference box's lengths
  double dt_silling = 0.0, dt_directional = 0.0, dt_network = 0.0;
  double body_size = 0.0, horizon = 0.0, thickness = 0.0;
  int atom_format = 0;        // the per-atom data's format
  std::string atom_fields;    // the row fields of the per-atom data, in order
};

// the state as a record's bytes
std::string family_record(const FamilyState &s);
// the state from a restart buffer: a tagged record, or the list of numbers
// of formats 3 to 5 (the format is the per-atom one); throws
// std::invalid_argument naming what is wrong
FamilyState family_state(const char *buf);
// what keeps a reader of per-atom format `format` with the row fields
// `fields` from continuing a state read from a file (empty: nothing)
std::string family_state_problem(const FamilyState &s, int format, const std::string &fields);

}    // namespace PeriShale

#endif
