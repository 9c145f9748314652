/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks' schedule of pair peri/shale: when the blocks compute
   (not on steps that tally energy or virial, not while LAMMPS
   re-neighbors often, not under minimize), for which particles (rebuilt
   whenever the partner indices change), the grid copy of the positions at
   every step, the blocks' forces, and what the log says of them. The
   blocks themselves are pure (peri_shale_lattice_blocks.h,
   peri_shale_bond_blocks.h); the pair style and its OpenMP variant call
   this class and keep none of its state.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_BLOCKS_H
#define LMP_PAIR_PERI_SHALE_BLOCKS_H

#include "peri_shale_bond_blocks.h"
#include "peri_shale_lattice_blocks.h"
#include "pointers.h"

#include <atomic>
#include <memory>
#include <vector>

namespace LAMMPS_NS {

class FixPeriShaleBonds;

class PairPeriShaleBlocks : protected Pointers {
 public:
  explicit PairPeriShaleBlocks(class LAMMPS *lmp) : Pointers(lmp) {}

  // at the setup of every run: the share of the blocks is logged at the
  // run's first step that uses them, the steps that tally are counted anew
  void run_setup();
  // before a step's loops (serial, every rank at the same step): whether
  // the blocks compute this step (never when not enabled, the pair_style
  // keyword); if so rebuilt when needed and their grids filled with the
  // positions. smin: per type the smallest breaking stretch of its bonds
  // (isotropic types; the plies' rows have their own)
  // tally_ok: a step that tallies only the global energy and virial, which
  // the blocks tally too (inv_h: 1 / the 2d thickness, for the areas)
  bool step(bool enabled, FixPeriShaleBonds *bonds, const double *smin, int evflag,
            bool tally_ok = false, double inv_h = 1.0);
  // whether the blocks compute this step (the last step() said so)
  bool on() const { return computing; }
  // the blocks' forces of this step, part `part` of `nparts` of the blocks
  // (f of block particles; the others and those that may break are left
  // to the rows: exact_flags()); called by each of nparts > 1 threads on a
  // step without tally, the threads take chunks of blocks as they finish
  // the last (the same forces)
  // (tsum, on a step that tallies: the accepted cells' energy and virial
  // are added to its PeriShale::TALLY_TERMS numbers)
  void force(const FixPeriShaleBonds *bonds, double reach, double **f, int part, int nparts,
             double *tsum = nullptr);
  // per owned particle: its broken entries when its block was built (-1:
  // in no block); while they are the same, the blocks compute it
  const int *nbroken_at_build() const { return nbroken.data(); }
  // per owned particle: 1 when a block left it to the exact loop this step
  // (cleared by the row loop as it takes them)
  char *exact_flags() { return exact.data(); }
  // changes whenever the blocks were rebuilt
  bigint build_stamp() const { return refresh; }
  // owned particles the blocks computed at the last rebuild (this rank)
  long particles_in_blocks() const { return lattice[0].rows_in_blocks + lattice[1].rows_in_blocks; }
  // owned particles times steps the blocks computed (this rank)
  bigint particle_steps() const { return steps_in_blocks; }
  // re-neighborings at which the blocks were kept, not built again
  bigint kept() const { return nkept; }
  double memory_usage() const;

  // (a build's cost in steps of the blocks' saving, measured on S3 and
  // the slab: about 16 in 2d, 35 in 3d)
  static constexpr bigint MIN_INTERVAL_2D = 20, MIN_INTERVAL_3D = 40;
  // the log's note on steps that tally comes after this many steps of a run
  static constexpr bigint TALLY_NOTE_STEPS = 100;
  // what a build takes before its table of distinct columns (an upper
  // estimate): bytes per bond entry (the offsets, the column numbers, the
  // columns' hash table) and per owned or ghost particle (kept: the grids,
  // the areas, the copy list, the cells' atoms, counts and stretches, some
  // 70; during the build: each atom's cell twice, the occupants, the rows'
  // order and patterns, some 90); the columns take at most COLUMN_BYTES_PER_ENTRY
  // (every column distinct), on a lattice some 0.01 to 0.3; the share of
  // the node's available memory the blocks may take
  static constexpr double BYTES_PER_ENTRY = 8.0, BYTES_PER_PARTICLE = 160.0;
  static constexpr double COLUMN_BYTES_PER_ENTRY = 16.0;
  static constexpr double MEMORY_SHARE = 0.8;

 private:
  // [0]: blocks along x; [1]: along y, for the particles [0] leaves out
  PeriShale::LatticeBlocks lattice[2];
  std::vector<int> nbroken;
  bool computing = false;
  bool tallying = false;          // this step's blocks tally
  std::vector<double> area[2];    // per lattice: the particles' areas by grid index
  bool uniform_area = false;      // ... all one value
  bigint area_stamp = -1;         // the build they are of (nbuilds)
  bigint nbuilds = 0;             // builds (or clearings, or checks) of the blocks so far
  bigint nkept = 0;               // ... of which checks that kept them
  bool any = false;
  PeriShale::BondBlockKernel kernel = nullptr;    // (chosen at each build)
  bigint refresh = -1;
  bigint seen_step = -1;    // step of the last change of the partner indices
  bigint steps_in_blocks = 0;
  int built_nlocal = -1, built_nall = -1;
  std::vector<double> smin_row;
  std::vector<char> exact;
  // steps without tally on threads: thread t's chunks of blocks are
  // [first_chunk(t), first_chunk(t + 1)), the next one it takes at
  // next_chunk[t]; a thread done with its own takes the others' next ones
  struct alignas(64) ChunkCounter {
    std::atomic<long> next{0};
  };
  std::unique_ptr<ChunkCounter[]> next_chunk;
  int nchunk_counters = 0;
  static constexpr long CHUNK_BLOCKS = 32;
  int report_pending = 0;
  double reported = -1.0;
  // steps of this run that tallied energy or virial (the exact rows compute
  // them) and that did not; a log line when most steps tally
  bigint tally_steps = 0, plain_steps = 0;
  bool tally_noted = false;
  // the memory rule: ranks on this node (0: not counted yet); the last
  // build's verdict (1: the blocks would not fit and stand aside) with the
  // bytes it wanted beyond what the blocks hold and the bytes it had
  int node_ranks = 0;
  double env_node_bytes = -1.0;    // PERI_SHALE_BLOCKS_MEMORY in bytes (-1: not set)
  int memory_refused = 0;
  double memory_wanted = 0.0, memory_allowed = 0.0;
  double memory_worst = 0.0;    // ... with every column distinct
  // whether a build for these bond lists fits in this rank's share of the
  // node's available memory (no communication: ranks decide alone), with
  // the bytes its column table may then take (< 0: no limit)
  bool memory_allows(const FixPeriShaleBonds *bonds, double &column_budget);

  // (re)builds the blocks when the partner indices changed (keeps them when
  // a refresh changed nothing they read)
  void rebuild_if_needed(FixPeriShaleBonds *bonds, const double *smin);
  PeriShale::LatticeRowsView rows_view(FixPeriShaleBonds *bonds, const double *smin);
  // logs how many particles the blocks compute (collective; at the first
  // step of a run that uses them, when the share changed since the last
  // report)
  void report(FixPeriShaleBonds *bonds, const double *smin);
  void note_tally_step(int evflag);
};

}    // namespace LAMMPS_NS

#endif
