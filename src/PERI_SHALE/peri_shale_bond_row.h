/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond force on one particle from its row of bond entries: the inner
   loop of pair peri/shale, as a pure function (no LAMMPS header), compiled
   for several instruction sets and picked at run time.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_ROW_H
#define LMP_PERI_SHALE_BOND_ROW_H

namespace PeriShale {

// One particle's row of bond entries k = 0 .. n-1: partner index j[k] (< 0:
// broken or lost, adds nothing), reference length r0[k], stiffness kb[k]
// (force density per unit of (r - r0)/r along the bond) and breaking length
// rb[k]. x: positions, 3 per particle; xi: this particle's position; self:
// its index. Adds nothing to f: writes the force density f[0..2] and
// returns true when an intact entry is longer than its breaking length (its
// force is included; the caller breaks it and calls again).
//
// Entry k is summed into lane k % 8 and the eight lanes are added in a
// fixed tree at the end: the arithmetic is the same, operation for
// operation, in every variant (no fused multiply-add), so all of them give
// bitwise the same result, whatever the entry count or the memory layout.
using BondRowFn = bool (*)(int n, const int *j, const double *r0, const double *kb,
                           const double *rb, const double *x, const double *xi, int self,
                           double *f);

bool bond_row_generic(int n, const int *j, const double *r0, const double *kb, const double *rb,
                      const double *x, const double *xi, int self, double *f);
bool bond_row_avx2(int n, const int *j, const double *r0, const double *kb, const double *rb,
                   const double *x, const double *xi, int self, double *f);
bool bond_row_avx512(int n, const int *j, const double *r0, const double *kb, const double *rb,
                     const double *x, const double *xi, int self, double *f);

// the fastest variant this CPU runs, and its name ("avx512", "avx2", "generic")
BondRowFn bond_row_best(const char **name = nullptr);
// a variant by name, or nullptr if this CPU cannot run it
BondRowFn bond_row_by_name(const char *name);

}    // namespace PeriShale

#endif
