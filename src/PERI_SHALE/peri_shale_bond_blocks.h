/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Bond blocks: the bond forces of particles on a regular lattice, eight
   neighbouring particles (cells along x) at a time. Their positions are
   copied into a grid (one array per component, in lattice order), so entry
   k of the eight particles reads eight consecutive partners: contiguous
   vector loads instead of the bond rows' gathers. No LAMMPS header:
   unit-tested on its own.

   The arithmetic is that of the bond rows (peri_shale_bond_rows.h), term
   for term and in the same order: the vector lanes run over the particles,
   each particle's sum over its entries keeps the rows' eight lane sums
   (entry k into lane sum k mod 8) and their fixed tree. So a particle's
   force is the same bits whether a block or a row computed it, on any CPU
   and with any vector width (test BondBlocks.BitwiseTheRows), and blocks
   change no result.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_BLOCKS_H
#define LMP_PERI_SHALE_BOND_BLOCKS_H

#include <cstddef>
#include <vector>

namespace PeriShale {

// particles (cells) per block; a multiple of every vector width used
constexpr int BLOCK_CELLS = 8;

// doubles per column of a block's constants: entry k's reference lengths of
// the eight cells, then their stiffnesses K
constexpr int BLOCK_COLUMN = 2 * BLOCK_CELLS;

// One block: cells c0 .. c0 + 7 of the grid, all with the same pattern of
// partners (entry k of cell c is the particle at grid index c + off[k]).
// Entry k's constants are a column of a table the blocks share: on a
// lattice most blocks' entries carry the same lengths and stiffnesses (the
// slab: 264 distinct columns among 116 800), so a block holds a column
// index per entry instead of 16 bytes per cell and entry.
struct BondBlock {
  long c0;                // grid index of the block's first cell
  int npad;               // entries per cell, padded to a multiple of 8
  const long *off;        // per entry: grid offset to the partner (0 for padding)
  const unsigned *col;    // per entry: its column of `cols`
  const double *cols;     // the columns: cols[BLOCK_COLUMN * col[k] + l] = xi of entry k
                          // of cell l, [... + BLOCK_CELLS + l] its K (0: padding, unused)
  const double *smin;     // [8]: each cell's smallest breaking stretch
  // [npad] or nullptr (every entry intact): bit l of live[k] set when entry
  // k of cell l is intact; a masked entry adds nothing and never flags its
  // cell, as a broken entry of the rows
  const unsigned char *live;
};

// The forces of one block: f[c * 8 + l] = component c of cell l's force
// (f has 3 x 8 doubles; the third component 0 in 2d). Returns a bit per
// cell (bit l): 1 when some entry of the cell has a length r > xi + smin xi
// or r > reach, as bond_rows_force_* flags a row for the exact loop; cells
// the caller does not use are computed too and must be ignored. g holds
// the grid's x, y and z arrays; every grid index a block reads (c0 + l +
// off[k] for l < 8) must lie in them. With tally (else nullptr; 7 x 8
// doubles): each cell's share of the global energy and virial, as the
// bond rows' tally computes them (bond_rows_tally_*), from g[3], the grid
// of the particles' areas (volumes in 3d); tally[c * 8 + l] = component c
// (energy, xx, yy, zz, xy, xz, yz) of cell l. g[4] (read only with
// tally): nullptr, or set when every particle of the grid has the same
// area (the energy term then needs no division; the same bits).
using BondBlockKernel = unsigned (*)(const BondBlock &block, const double *const *g, double reach,
                                     double *f, double *tally);

// The kernel for a dimension (2 or 3) with the widest vector instructions
// this CPU and this build have.
BondBlockKernel bond_block_kernel(int dimension);
// A given variant ("avx512f", "avx2" or "default"), or nullptr when this
// build or this CPU does not have it (for the tests).
BondBlockKernel bond_block_kernel(int dimension, const char *isa);
// The variant bond_block_kernel(dimension) chooses, for the log.
const char *bond_block_isa();

// ---- the variants, one per translation unit (each compiled with its own
// instruction-set flags; see CMakeLists.txt) ----
unsigned bond_block_force_2d_default(const BondBlock &, const double *const *, double, double *,
                                     double *);
unsigned bond_block_force_3d_default(const BondBlock &, const double *const *, double, double *,
                                     double *);
unsigned bond_block_force_2d_avx2(const BondBlock &, const double *const *, double, double *,
                                  double *);
unsigned bond_block_force_3d_avx2(const BondBlock &, const double *const *, double, double *,
                                  double *);
unsigned bond_block_force_2d_avx512(const BondBlock &, const double *const *, double, double *,
                                    double *);
unsigned bond_block_force_3d_avx512(const BondBlock &, const double *const *, double, double *,
                                    double *);
// whether the unit was compiled with its instruction set (a build without
// the flags compiles the generic code there: correct, not faster)
bool bond_block_avx2_compiled();
bool bond_block_avx512_compiled();

}    // namespace PeriShale

#endif
