/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PLY_ROWS_H
#define LMP_PERI_SHALE_PLY_ROWS_H

#include "pointers.h"

namespace LAMMPS_NS {

// The per-entry constants that only anisotropic plies need: the direction
// factor g of each entry's micro-modulus, its breaking stretch, and per row
// the smallest breaking stretch of its entries. Rebuilt from the bond model
// at every re-neighboring (peri_shale_row_constants.h), so they never
// travel and are not in restart files; a body without plies allocates
// nothing (16 bytes per entry saved).
class PeriShalePlyRows : protected Pointers {
 public:
  explicit PeriShalePlyRows(class LAMMPS *lmp) : Pointers(lmp) {}
  ~PeriShalePlyRows() override;
  // room for nrows rows of width entries (contents undefined after a change)
  void ensure(int nrows, int width);
  double **g = nullptr;      // per entry micro-modulus factor
  double **s = nullptr;      // per entry breaking stretch
  double *smin = nullptr;    // per row min of s
  double memory_usage() const;

 private:
  int rows = 0, width = 0;
};

}    // namespace LAMMPS_NS

#endif
