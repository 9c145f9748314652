/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Which particles' bonds the bond blocks (peri_shale_bond_blocks.h)
   compute, and the grid they read: built from the reference positions and
   the bond rows of one rank (its owned particles and their ghost partners)
   whenever the rows' partner indices change. No LAMMPS header.

   A particle goes into a block when its reference position is a point of
   a regular lattice, every partner sits at a lattice offset (the reference
   vector an integer multiple of the spacings) at a grid cell no other
   particle claims (a broken entry's partner only has to be on the rank, for
   its offset: the entry is masked), and at least BLOCK_MIN_CELLS particles
   of consecutive cells along the fast axis share its pattern of offsets.
   The others stay with the rows. A particle whose bond breaks after the
   build leaves its block at once (the caller compares its broken count with
   cell_nbroken); the next build takes it back with the entry masked.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_LATTICE_BLOCKS_H
#define LMP_PERI_SHALE_LATTICE_BLOCKS_H

#include "peri_shale_bond_blocks.h"

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace PeriShale {

class EntryConstants;

// fewest used cells for a block (a block costs eight cells' work)
constexpr int BLOCK_MIN_CELLS = 4;

// What the build reads: the bond fix's arrays and the reference box.
struct LatticeRowsView {
  int nlocal = 0;                               // owned particles (rows)
  int nall = 0;                                 // owned + ghost
  const double *x0 = nullptr;                   // reference positions, 3 per atom (owned and ghost)
  const int *npartner = nullptr;                // per row: entries
  int *const *link = nullptr;                   // per entry: partner's local index, < 0 broken
  const EntryConstants *constants = nullptr;    // per entry: reference length and K
  const int *nbroken = nullptr;                 // per row: broken or lost entries
  const double *smin = nullptr;                 // per row: smallest breaking stretch
  double prd[3] = {0.0, 0.0, 0.0};    // reference box lengths (minimum image where periodic)
  int periodic[3] = {0, 0, 0};
  // current positions (3 per atom) and box lengths: which periodic image a
  // particle is in now (optional)
  const double *x = nullptr;
  double box[3] = {0.0, 0.0, 0.0};
  // a broken entry's partner (its local index, or -1 when it is not on this
  // rank) from the entry's link value; without it rows with a broken entry
  // stay with the rows
  std::function<int(int)> broken_partner;
  const char *skip = nullptr;    // per row: 1 = leave out (in other blocks)
  int fast_axis = 0;             // the axis along which a block's cells lie (0 x, 1 y)
  // the most bytes the blocks' table of distinct columns may take (< 0: no
  // limit); a build whose table would grow beyond it leaves no block (and
  // says so in over_budget)
  double column_budget = -1.0;
};

struct LatticeBlocks {
  std::vector<BondBlock> blocks;
  std::vector<int> cell_atom;                // per block 8 local indices (-1: unused cell)
  std::vector<int> cell_nbroken;             // their broken entries at the build
  std::vector<char> in_block;                // per owned particle: computed by a block
  std::vector<std::pair<int, long>> copy;    // (atom, grid index): positions to copy
  std::vector<double> grid[3];               // the grid's positions (x, y, z)
  long rows_in_blocks = 0;                   // owned particles in blocks
  long entries_in_blocks = 0;                // their entries
  // storage the blocks point into: the patterns' offsets, each block's
  // column per entry, the distinct columns (BLOCK_COLUMN doubles each)
  std::vector<long> offsets;
  std::vector<unsigned> col;
  std::vector<double> cols, smin;
  std::vector<unsigned char> live;
  std::vector<std::uint32_t> scratch_offsets;    // (the build's, kept for its capacity)
  std::vector<std::uint32_t> scratch_slots;      // (the columns' hash table, the same)
  bool over_budget = false;    // the last build's columns would not fit column_budget
  // the last build took its offsets from the atoms' own cells (else from
  // each entry's reference vector: a periodic box not a whole number of
  // cells)
  bool offsets_by_cell = false;
  void clear();
};

// Builds the blocks for the rows in `v` (anything in `out` is replaced).
// Leaves no block when the particles are not on a lattice.
void build_lattice_blocks(const LatticeRowsView &v, LatticeBlocks &out);

// Whether the blocks `lb` compute exactly what a build for the rows in `v`
// would let them compute: every block cell's particle has the broken
// count, smallest breaking stretch, lengths and stiffnesses (bit for bit)
// and live entries the block holds, and each live entry's partner is the
// atom the grid copies into the cell the entry reads. Then the blocks may
// be kept when the lists were refreshed with nothing changed (a run after
// `run 0`), at about a third of a build's cost. v.nlocal and v.nall must be
// those of the build.
bool lattice_blocks_still_valid(const LatticeRowsView &v, const LatticeBlocks &lb);

// The same check, with the block cells whose particle has broken a bond
// since the build set apart: those the rows compute anyway (the blocks'
// users skip a cell whose broken count is not the build's), so the blocks
// may also be kept while bonds break, the rows computing more particles
// until the next build. valid: every other block cell reads what a build
// would give it; cells_changed and entries_changed: the cells set apart
// and their entries. nthreads > 1: on as many OpenMP threads (the same
// answer). lattice_blocks_still_valid is valid with no cell set apart.
struct LatticeBlocksCheck {
  bool valid = true;
  long cells_changed = 0;
  long entries_changed = 0;
};
LatticeBlocksCheck check_lattice_blocks(const LatticeRowsView &v, const LatticeBlocks &lb,
                                        int nthreads = 1);
// (for bench/rows_micro.cpp, which also builds against older sources)
#define PERI_SHALE_HAVE_BLOCKS_STILL_VALID 1

}    // namespace PeriShale

#endif
