/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks' schedule of pair peri/shale (see the header).
------------------------------------------------------------------------- */

#include "pair_peri_shale_blocks.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "peri_shale_bond_rows.h"
#include "update.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;

namespace {
// MemAvailable of /proc/meminfo in bytes (Linux); a negative value where it
// cannot be read
double available_memory()
{
  FILE *fp = fopen("/proc/meminfo", "r");
  if (!fp) return -1.0;
  char line[256];
  double kb = -1.0;
  while (fgets(line, sizeof(line), fp))
    if (strncmp(line, "MemAvailable:", 13) == 0) {
      kb = atof(line + 13);
      break;
    }
  fclose(fp);
  return kb < 0.0 ? -1.0 : 1024.0 * kb;
}
}    // namespace

/* ---------------------------------------------------------------------- */

void PairPeriShaleBlocks::run_setup()
{
  // (collective: the pair's setup runs on every rank)
  if (node_ranks == 0) {
    MPI_Comm node;
    MPI_Comm_split_type(world, MPI_COMM_TYPE_SHARED, comm->me, MPI_INFO_NULL, &node);
    MPI_Comm_size(node, &node_ranks);
    MPI_Comm_free(&node);
  }
  // the memory the blocks may take on a node (GB), read at every run: a
  // value that is not a number >= 0 is an error, not a silent default
  env_node_bytes = -1.0;
  const char *env = getenv("PERI_SHALE_BLOCKS_MEMORY");
  if (env && *env) {
    char *end = nullptr;
    const double gb = strtod(env, &end);
    while (end && (*end == ' ' || *end == '\t')) end++;
    if (end == env || (end && *end) || !(gb >= 0.0))
      error->all(FLERR,
                 "Pair peri/shale: PERI_SHALE_BLOCKS_MEMORY={} is not a memory in GB per node "
                 "(a number >= 0, e.g. 8)",
                 env);
    env_node_bytes = gb * 1.0e9;
  }
  report_pending = 1;
  tally_steps = plain_steps = 0;
  tally_noted = false;
}

/* ----------------------------------------------------------------------
   the bond blocks for the current partner indices (rebuilt when they
   change: at re-neighboring, or when atoms moved between runs)
------------------------------------------------------------------------- */

void PairPeriShaleBlocks::rebuild_if_needed(FixPeriShaleBonds *bonds, const double *smin)
{
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  if (refresh == bonds->refresh_count() && built_nlocal == nlocal && built_nall == nall) return;
  refresh = bonds->refresh_count();
  nbuilds++;
  const bool same_counts = built_nlocal == nlocal && built_nall == nall;
  built_nlocal = nlocal;
  built_nall = nall;
  // a build costs some 16 (2d) to 35 (3d) steps of what the blocks save:
  // when LAMMPS re-neighbors more often than that, the rows compute
  // everything until the next re-neighboring comes later (the results are
  // the same bits either way)
  const bigint now = update->ntimestep;
  const bigint often = domain->dimension == 2 ? MIN_INTERVAL_2D : MIN_INTERVAL_3D;
  // (two set-ups at one step, run 0 then a run, are no frequent
  // re-neighboring: the blocks, which now compute the set-up's tally step,
  // would otherwise stand aside until the next one)
  const bool frequent = seen_step >= 0 && now - seen_step < often && now != seen_step;
  // (the steps since the lists changed before: how long the blocks built or
  // kept now may last)
  const bigint interval = seen_step >= 0 ? now - seen_step : 0;
  seen_step = now;
  if (frequent) {
    memory_refused = 0;
    for (auto &lb : lattice) lb.clear();
    nbroken.assign(nlocal, -1);
    any = false;
    return;
  }
  // the lists were refreshed with the same atom counts: when every block
  // cell still reads what a build would give it (the second set-up of `run
  // 0` then a run, a re-neighboring where no atom moved), the blocks stay
  // (checked entry by entry, about a third of a build: S3's rows 8.6
  // against 29.5 ms in bench/rows.sh, on the OpenMP style's threads; the
  // same bits either way). Cells whose particle broke a bond since the
  // build are the rows' until the next build: kept while the rows' extra
  // cost for them over the interval the lists last changed in stays below
  // what a build costs (about `often` steps of what the blocks save on all
  // their entries)
  PeriShale::LatticeRowsView v = rows_view(bonds, smin);
  if (any && same_counts) {
    const int nthreads = comm->nthreads;
    const PeriShale::LatticeBlocksCheck c0 =
        PeriShale::check_lattice_blocks(v, lattice[0], nthreads);
    const PeriShale::LatticeBlocksCheck c1 =
        c0.valid ? PeriShale::check_lattice_blocks(v, lattice[1], nthreads) : c0;
    if (c0.valid && c1.valid) {
      const double changed = static_cast<double>(c0.entries_changed + c1.entries_changed);
      const double held =
          static_cast<double>(lattice[0].entries_in_blocks + lattice[1].entries_in_blocks);
      if (changed == 0.0 ||
          changed * static_cast<double>(MAX(interval, 1)) < static_cast<double>(often) * held) {
        nkept++;
        return;
      }
    }
  }
  double column_budget = -1.0;
  if (!memory_allows(bonds, column_budget)) {
    for (auto &lb : lattice) lb.clear();
    nbroken.assign(nlocal, -1);
    any = false;
    return;
  }
  kernel = PeriShale::bond_block_kernel(domain->dimension);
  // blocks along x, then the particles left (the edge columns, whose
  // family shape changes along x) in blocks along y
  v.column_budget = column_budget;
  PeriShale::build_lattice_blocks(v, lattice[0]);
  v.skip = lattice[0].in_block.data();
  v.fast_axis = 1;
  if (column_budget >= 0.0)
    v.column_budget = MAX(0.0, column_budget - lattice[0].cols.size() * sizeof(double));
  PeriShale::build_lattice_blocks(v, lattice[1]);
  if (lattice[0].over_budget || lattice[1].over_budget) {
    // (the columns are distinct enough, as for random stiffnesses, that the
    // table would not fit: the rule's verdict as if it had been foreseen)
    for (auto &lb : lattice) lb.clear();
    nbroken.assign(nlocal, -1);
    any = false;
    memory_refused = 1;
    memory_wanted = memory_worst;
    return;
  }
  // per owned particle: its broken entries when its block was built (-1:
  // in no block); while they are the same, the block computes it
  nbroken.assign(nlocal, -1);
  for (const auto &lb : lattice)
    for (std::size_t c = 0; c < lb.cell_atom.size(); c++)
      if (lb.cell_atom[c] >= 0) nbroken[lb.cell_atom[c]] = lb.cell_nbroken[c];
  any = !lattice[0].blocks.empty() || !lattice[1].blocks.empty();
}

/* ----------------------------------------------------------------------
   what a build reads: the bond fix's rows, the rows' smallest breaking
   stretches (into smin_row), the reference box
------------------------------------------------------------------------- */

PeriShale::LatticeRowsView PairPeriShaleBlocks::rows_view(FixPeriShaleBonds *bonds,
                                                          const double *smin)
{
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  const double *srow = bonds->row_min_stretch();
  smin_row.resize(nlocal);
  for (int i = 0; i < nlocal; i++) smin_row[i] = srow ? srow[i] : smin[atom->type[i]];
  PeriShale::LatticeRowsView v;
  v.nlocal = nlocal;
  v.nall = nall;
  v.x0 = nall ? atom->x0[0] : nullptr;
  v.npartner = bonds->npartner_of();
  v.link = bonds->partner_index();
  v.constants = &bonds->constants();
  v.nbroken = bonds->nbroken_of();
  v.smin = smin_row.data();
  v.x = nall ? atom->x[0] : nullptr;
  for (int c = 0; c < 3; c++) {
    v.prd[c] = bonds->reference_box_length(c);
    v.periodic[c] = domain->periodicity[c];
    v.box[c] = domain->prd[c];
  }
  // a broken entry's partner, for its offset (any image: only its
  // reference position is read)
  v.broken_partner = [this](int link) {
    return (link < 0 && link != FixPeriShaleBonds::LOST_PARTNER) ? atom->map(-link) : -1;
  };
  return v;
}

void PairPeriShaleBlocks::report(FixPeriShaleBonds *bonds, const double *smin)
{
  rebuild_if_needed(bonds, smin);
  const int *npartner = bonds->npartner_of();
  double mine[4] = {0.0, static_cast<double>(atom->nlocal), 0.0, 0.0};
  for (const auto &lb : lattice) {
    mine[0] += lb.rows_in_blocks;
    mine[2] += lb.entries_in_blocks;
  }
  for (int i = 0; i < atom->nlocal; i++) mine[3] += npartner[i];
  double all[4];
  MPI_Allreduce(mine, all, 4, MPI_DOUBLE, MPI_SUM, world);
  const double share = all[3] > 0.0 ? all[2] / all[3] : 0.0;
  // (the memory rule's verdicts of the last builds)
  double mem[3] = {static_cast<double>(memory_refused), memory_refused ? memory_wanted : 0.0,
                   memory_refused ? memory_allowed : 0.0};
  double memall[3];
  MPI_Allreduce(mem, memall, 1, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(mem + 1, memall + 1, 2, MPI_DOUBLE, MPI_MAX, world);
  if (memall[0] > 0.0 && comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: bond blocks stand aside on {:.0f} of {} ranks for memory: a "
                   "build would take {:.3g} GB more there, {:.3g} GB is that rank's share of the "
                   "node's memory ({:.0f} % of MemAvailable, or PERI_SHALE_BLOCKS_MEMORY GB per "
                   "node); the bond rows compute those particles (the same results)\n",
                   memall[0], comm->nprocs, memall[1] / 1.0e9, memall[2] / 1.0e9,
                   100.0 * MEMORY_SHARE);
  if (share == reported) return;
  reported = share;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: bond blocks ({}) compute {:.0f} of {:.0f} particles, {:.1f} % of "
                   "the bond entries (the rest: bond rows)\n",
                   PeriShale::bond_block_isa(), all[0], all[1], 100.0 * share);
}

bool PairPeriShaleBlocks::step(bool enabled, FixPeriShaleBonds *bonds, const double *smin,
                               int evflag_now, bool tally_ok, double inv_h)
{
  // (energy and virial steps and minimization take the exact loop)
  computing = false;
  if (!enabled) return false;
  // (a step that tallies only the global energy and virial: the blocks
  // tally it, with the rows, when tally_ok)
  tallying = evflag_now && tally_ok;
  if (update->whichflag == 1 && !tally_ok) note_tally_step(evflag_now);
  if ((evflag_now && !tally_ok) || update->whichflag == 2) return false;
  rebuild_if_needed(bonds, smin);
  if (report_pending) {
    report_pending = 0;
    report(bonds, smin);    // (collective: every rank is here at the same step)
  }
  if (!any) return false;
  steps_in_blocks += particles_in_blocks();
  // (cleared by the row loop as it takes them)
  exact.resize(atom->nlocal, 0);
  // (the positions' copy on the OpenMP style's threads too: each grid
  // cell is written by one copy entry, so any split gives the same grid)
  double *const *x = atom->x;
  const int nthreads = comm->nthreads;
  for (auto &lb : lattice) {
    const long n = static_cast<long>(lb.copy.size());
    const std::pair<int, long> *cp = lb.copy.data();
    double *g0 = lb.grid[0].data(), *g1 = lb.grid[1].data(), *g2 = lb.grid[2].data();
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && n > 4096) schedule(static)
#endif
    for (long m = 0; m < n; m++) {
      const int a = cp[m].first;
      const long c = cp[m].second;
      g0[c] = x[a][0];
      g1[c] = x[a][1];
      g2[c] = x[a][2];
    }
  }
  (void) nthreads;
  // the particles' areas (volumes in 3d) for the tally (1 where no particle)
  // (and whether they are all one value: then the kernel's energy term
  // needs no division)
  // (once per build: the areas change only with the kernel's stiffnesses,
  // at a set-up or re-neighboring, where the blocks are built again)
  if (tallying && area_stamp != nbuilds) {
    area_stamp = nbuilds;
    uniform_area = true;
    double first = -1.0;
    for (int p = 0; p < 2; p++) {
      area[p].assign(lattice[p].grid[0].size(), 1.0);
      for (const auto &c : lattice[p].copy) {
        const double a = atom->vfrac[c.first] * inv_h;
        area[p][c.second] = a;
        if (first < 0.0) first = a;
        uniform_area = uniform_area && a == first;
      }
    }
  }
  // (each thread's counter at its own first chunk)
  if (nchunk_counters != nthreads) {
    next_chunk.reset(new ChunkCounter[nthreads]);
    nchunk_counters = nthreads;
  }
  {
    const long nchunks = static_cast<long>(
        (lattice[0].blocks.size() + lattice[1].blocks.size() + CHUNK_BLOCKS - 1) / CHUNK_BLOCKS);
    for (int t = 0; t < nthreads; t++)
      next_chunk[t].next.store(nchunks * t / nthreads, std::memory_order_relaxed);
  }
  computing = true;
  return true;
}

/* ----------------------------------------------------------------------
   the blocks compute no energy or virial: a step that tallies them takes
   the exact rows (the same forces, several times the cost). LAMMPS asks
   for them at thermo steps and for computes of pe or pressure; since
   LAMMPS 4 Jul 2026 also at every step of a fix print or fix ave/time
   (Modify::addstep_compute schedules every such compute, used or not).
   When most of a run's steps tally, the log says so, once per run.
------------------------------------------------------------------------- */

void PairPeriShaleBlocks::note_tally_step(int evflag_now)
{
  if (evflag_now)
    tally_steps++;
  else
    plain_steps++;
  const bigint n = tally_steps + plain_steps;
  if (tally_noted || n < TALLY_NOTE_STEPS || 2 * tally_steps <= n) return;
  tally_noted = true;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: bond blocks stand aside on steps that tally energy or virial: "
                   "{} of the first {} steps of this run did (thermo output, computes of pe or "
                   "pressure, and with LAMMPS 4 Jul 2026 or newer every step of a fix print or "
                   "fix ave/time); those steps take the vectorised bond rows (tally rows, "
                   "the default) or the exact loop (tally exact): the same results, slower; "
                   "print less often to run faster\n",
                   tally_steps, n);
}

void PairPeriShaleBlocks::force(const FixPeriShaleBonds *bonds, double reach, double **f, int part,
                                int nparts, double *tsum)
{
  const PeriShale::BondBlockKernel kern = kernel;
  const int *nbroken_now = bonds->nbroken_of();
  constexpr int W = PeriShale::BLOCK_CELLS;
  constexpr int NT = PeriShale::TALLY_TERMS;
  double out[3 * W], tl[NT * W];
  double *const tally = (tallying && tsum) ? tl : nullptr;
  // blocks [from, to) of grid q
  auto blocks_of = [&](int q, std::size_t from, std::size_t to) {
    auto &lb = lattice[q];
    const double *g[5] = {lb.grid[0].data(), lb.grid[1].data(), lb.grid[2].data(),
                          tally ? area[q].data() : nullptr,
                          (tally && uniform_area) ? area[q].data() : nullptr};
    for (std::size_t b = from; b < to; b++) {
      const unsigned suspect = kern(lb.blocks[b], g, reach, out, tally);
      const int *atoms = lb.cell_atom.data() + b * W;
      const int *nb0 = lb.cell_nbroken.data() + b * W;
      for (int l = 0; l < W; l++) {
        const int i = atoms[l];
        // (a particle whose bond broke since the build is the rows')
        if (i < 0 || nbroken_now[i] != nb0[l]) continue;
        if ((suspect >> l) & 1u) {
          exact[i] = 1;
          continue;
        }
        f[i][0] += out[l];
        f[i][1] += out[W + l];
        f[i][2] += out[2 * W + l];
        if (tally)
          for (int c = 0; c < NT; c++) tsum[c] += tl[c * W + l];
      }
    }
  };
  if (nparts > 1 && !tally && nparts == nchunk_counters) {
    // (threads, no tally: each thread its own contiguous chunks first, in
    // order, the grid cells its share of the copy wrote; then the chunks
    // the others have not taken yet, so a thread slowed by the machine's
    // load holds no other up. Each block particle's force is written once,
    // so any thread gives the same bits.)
    const std::size_t nb0 = lattice[0].blocks.size(), nball = nb0 + lattice[1].blocks.size();
    const long nchunks = static_cast<long>((nball + CHUNK_BLOCKS - 1) / CHUNK_BLOCKS);
    for (int k = 0; k < nparts; k++) {
      const int t = (part + k) % nparts;
      const long last = nchunks * (t + 1) / nparts;
      for (;;) {
        const long c = next_chunk[t].next.fetch_add(1, std::memory_order_relaxed);
        if (c >= last) break;
        const std::size_t from = static_cast<std::size_t>(c) * CHUNK_BLOCKS;
        const std::size_t to = std::min(nball, from + CHUNK_BLOCKS);
        if (from < nb0) blocks_of(0, from, std::min(to, nb0));
        if (to > nb0) blocks_of(1, std::max(from, nb0) - nb0, to - nb0);
      }
    }
    return;
  }
  // (one thread, or a step that tallies: a fixed share per thread, so the
  // threads' sums of the energy and virial are the same at every run)
  for (int q = 0; q < 2; q++) {
    const std::size_t nb = lattice[q].blocks.size();
    blocks_of(q, nb * part / nparts, nb * (part + 1) / nparts);
  }
}

/* ----------------------------------------------------------------------
   the blocks take some 6 to 8 bytes per bond entry on top of the bond
   lists, and their table of distinct columns up to 16 more (on a lattice
   a few hundredths of that): before a build, the memory it would add
   beyond what the blocks hold already must fit in this rank's share of
   the node's available memory (MEMORY_SHARE of MemAvailable, split evenly
   among the node's ranks; the environment variable
   PERI_SHALE_BLOCKS_MEMORY, in GB per node, sets the node's amount
   instead), and the rest of that share bounds the table (a build that
   would pass it is dropped). Otherwise the blocks stand aside until the
   next build (the rows compute every particle: the same results) and the
   log says so.
------------------------------------------------------------------------- */

bool PairPeriShaleBlocks::memory_allows(const FixPeriShaleBonds *bonds, double &column_budget)
{
  column_budget = -1.0;
  const int nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  const int *npartner = bonds->npartner_of();
  double entries = 0.0;
  for (int i = 0; i < nlocal; i++) entries += npartner[i];
  const double wanted = BYTES_PER_ENTRY * entries + BYTES_PER_PARTICLE * nall - memory_usage();
  double node_bytes = env_node_bytes;
  if (node_bytes < 0.0) {
    const double avail = available_memory();
    if (avail < 0.0) {
      memory_refused = 0;    // (unknown: no rule)
      return true;
    }
    node_bytes = MEMORY_SHARE * avail;
  }
  const double allowed = node_bytes / MAX(node_ranks, 1);
  memory_refused = (wanted > allowed) ? 1 : 0;
  memory_wanted = wanted;
  memory_worst = wanted + COLUMN_BYTES_PER_ENTRY * entries;
  memory_allowed = allowed;
  if (!memory_refused) column_budget = allowed - wanted;
  return !memory_refused;
}

/* ---------------------------------------------------------------------- */

double PairPeriShaleBlocks::memory_usage() const
{
  double bytes = nbroken.capacity() * sizeof(int) + exact.capacity();
  for (const auto &lb : lattice)
    bytes += lb.blocks.capacity() * sizeof(PeriShale::BondBlock) +
        (lb.cell_atom.capacity() + lb.cell_nbroken.capacity() + lb.in_block.capacity() / 4.0 +
         lb.scratch_offsets.capacity()) *
            sizeof(int) +
        lb.copy.capacity() * 16.0 + lb.offsets.capacity() * sizeof(long) + lb.live.capacity() +
        (lb.col.capacity() + lb.scratch_slots.capacity()) * sizeof(unsigned) +
        (lb.grid[0].capacity() * 3 + lb.cols.capacity() + lb.smin.capacity()) * sizeof(double);
  return bytes;
}
