/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond forces of one particle's row of entries, written so that the
   compiler vectorises them, with runtime dispatch to the widest vector
   instructions of the CPU (AVX-512, AVX2, or x86-64's SSE2 baseline). No
   LAMMPS header: unit-tested on its own.

   The bond arithmetic, defined here once for every path of the kernel:
   r = sqrt(dx^2 + dy^2 [+ dz^2]), the force factor q = K (r - xi) / r, the
   entry's force q (dx, dy, dz), and the row's sum in BOND_LANES lanes:
   entry k goes to lane k mod 8 (a vector add per 8 entries instead of a
   chain of dependent scalar adds), and the lanes are added in a fixed tree
   at the end. All of it is IEEE operations in a fixed order, compiled
   without fused multiply-add (-ffp-contract=off for this file), so any
   CPU, any clone and any vector width gives the same bits. The exact loop
   of the pair style takes its lengths and its forces from these functions
   too, so a row's force does not depend on which path computed it (energy
   steps or not), nor on the flags the rest of LAMMPS is compiled with.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_ROWS_H
#define LMP_PERI_SHALE_BOND_ROWS_H

#include <cstddef>

namespace PeriShale {

// One row of bond entries of particle i.
struct BondRow {
  int n;                 // number of entries
  const int *j;          // local index of each partner, < 0 when broken or lost
  const double *xi;      // reference lengths
  const double *k;       // K = c A_j / xi of each entry
  const double *x;       // positions, 3 per atom (LAMMPS's x[0])
  int i;                 // the particle itself
  double stretch_min;    // smallest breaking stretch of the row's entries
  double reach;          // longest length any entry may reach
  // (the lengths and stiffnesses as shared pairs, peri_shale_entry_constants.h:
  // where c is not null, entry k's are pairs[2 c[k]] and pairs[2 c[k] + 1],
  // and xi and k are not read; the batch functions only)
  const int *c = nullptr;
  const double *pairs = nullptr;
};

// lanes of a row's sum (fixed: part of the arithmetic, not of the CPU)
constexpr int BOND_LANES = 8;
// a row's entries padded to a multiple of the lanes, and the lanes' sum in
// the one fixed tree every vectorised row sum uses
inline int bond_lanes_padded(int n)
{
  return (n + BOND_LANES - 1) / BOND_LANES * BOND_LANES;
}
inline double bond_lane_sum(const double *a)
{
  return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

// rows per call of bond_rows_force_*
constexpr int BOND_ROWS_PER_CALL = 4;

// Doubles of scratch that bond_rows_force_* and bond_rows_tally_* need for
// rows of up to `stride` entries.
std::size_t bond_rows_scratch(int stride);

// The global energy and virial of the rows (the steps that tally them):
// per row TALLY_TERMS numbers, its end's share of the energy and of the
// virial xx, yy, zz, xy, xz, yz, as the exact loop tallies them (the
// energy from the entries' stiffnesses: K (r - xi)^2 (1 + a_i / a_j) / 8,
// the same number as c s^2 xi (a_i + a_j) / 8 to round-off), summed in
// the lanes. A particle's area is its volume times inv_h (2d; 1 in 3d).
constexpr int TALLY_TERMS = 7;
struct RowTallyInputs {
  const double *vfrac = nullptr;    // per local and ghost particle
  double inv_h = 1.0;
  // every local and ghost particle has the same volume (the energy term
  // then needs no division: the same bits)
  bool uniform = false;
};

// Up to BOND_ROWS_PER_CALL rows at once: per row r, exact[r] = 1 when some
// intact entry has a length r > xi + stretch_min xi or r > reach (it may
// break or be lost: the caller's exact loop decides, then calls again with
// stretch_min and reach infinite); else exact[r] = 0 and f[3r .. 3r+2] =
// the row's force (the third component 0 in 2d). Returns the number of rows
// left to the exact loop.
int bond_rows_force_2d(const BondRow *rows, int nrows, int stride, double *f, double *scratch,
                       int *exact);
int bond_rows_force_3d(const BondRow *rows, int nrows, int stride, double *f, double *scratch,
                       int *exact);
// the same, and for each row not left to the exact loop its tally in
// tally[TALLY_TERMS r ..] (the forces bit for bit those of bond_rows_force_*)
int bond_rows_tally_2d(const BondRow *rows, int nrows, int stride, double *f, double *scratch,
                       int *exact, const RowTallyInputs &in, double *tally);
int bond_rows_tally_3d(const BondRow *rows, int nrows, int stride, double *f, double *scratch,
                       int *exact, const RowTallyInputs &in, double *tally);

// One row: adds its force to f (2 or 3 components) and returns 0, or
// returns 1 and leaves f alone (the contract above). scratch holds
// bond_rows_scratch(row.n) doubles.
int bond_row_force_2d(const BondRow &row, double *f, double *scratch);
int bond_row_force_3d(const BondRow &row, double *f, double *scratch);

// The length r of every entry of the row as the force sees it (any
// value for broken entries), for the exact loop's decisions.
void bond_row_lengths(const BondRow &row, int dimension, double *r);

// The length of a reference bond vector d (3 components, the third 0 in
// 2d): the one arithmetic of every reference length, so that families
// built at set-up and lengths restored from a restart file (which does not
// store them) have the same bits.
double bond_vector_length(const double *d);

// For the tests: the same arithmetic as a plain loop over the entries (no
// clones, no vector code), with the same contract; and the textbook loop
// (summed in entry order), which agrees to round-off.
int bond_row_force_lanes(const BondRow &row, int dimension, double *f);
int bond_row_force_reference(const BondRow &row, int dimension, double *f);

// The instruction set the dispatch chose on this CPU ("avx512f", "avx2"
// or "default"), for the log.
const char *bond_row_isa();

}    // namespace PeriShale

#endif
