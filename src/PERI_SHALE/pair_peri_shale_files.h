/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   What pair peri/shale reads from files: the entries of a material file
   (pair_coeff * * file ...) and its restart record, each read on rank 0
   and broadcast, so that every rank returns the same. The parsing is pure
   (peri_shale_pair_input.h, peri_shale_pair_record.h); this class reads no
   pair.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_FILES_H
#define LMP_PAIR_PERI_SHALE_FILES_H

#include "peri_shale_material.h"
#include "peri_shale_record.h"
#include "pointers.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairPeriShaleFiles : protected Pointers {
 public:
  explicit PairPeriShaleFiles(class LAMMPS *lmp) : Pointers(lmp) {}
  // the materials of a material file in units si (found as LAMMPS finds
  // potential files)
  std::vector<PeriShale::Material> read_materials(const std::string &file);
  // the pair's restart record at the file's position: a tagged record, or
  // the data of an old layout for ntypes types as one (settings_only: a
  // tagged record only)
  PeriShale::Record read_record(FILE *fp, bool settings_only, int ntypes);

 private:
  void bcast_material(PeriShale::Material &m);
};

}    // namespace LAMMPS_NS

#endif
