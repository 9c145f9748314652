/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   compute ID group peri/shale/crack/tips keyword value ...
     threshold phi   damage above which a particle belongs to a crack (0.35)
     link L          particles closer than L are in the same crack (m; 2 dx)
     max N           number of cracks reported, largest first (10)
     branch W        a crack wider than W has branched (m; 4 horizons)
------------------------------------------------------------------------- */

#include "compute_peri_shale_crack_tips.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_cracks.h"
#include "peri_shale_physics.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

static constexpr int NCOLS = 8;
static constexpr int NVEC = 10;

/* ---------------------------------------------------------------------- */

ComputePeriShaleCrackTips::ComputePeriShaleCrackTips(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), threshold(0.35), link_user(0.0), link(0.0), branch_user(0.0),
    branch(0.0), first_branch(-1.0), maxcracks(10), table(nullptr), last(-1), bonds(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "compute peri/shale/crack/tips", error);
    if (strcmp(arg[iarg], "threshold") == 0) {
      threshold = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (threshold < 0.0 || threshold >= 1.0)
        error->all(FLERR, "Compute {} threshold must be in [0, 1), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "link") == 0) {
      link_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(link_user > 0.0))
        error->all(FLERR, "Compute {} link must be > 0 (m), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "branch") == 0) {
      branch_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(branch_user > 0.0))
        error->all(FLERR, "Compute {} branch must be > 0 (m), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "max") == 0) {
      maxcracks = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxcracks < 1) error->all(FLERR, "Compute {} max must be >= 1, got {}", style, maxcracks);
    } else {
      error->all(FLERR, "Unknown compute {} keyword {} (expected threshold, link, branch, max)",
                 style, arg[iarg]);
    }
    iarg += 2;
  }
  vector_flag = 1;
  size_vector = NVEC;
  array_flag = 1;
  size_array_rows = maxcracks;
  size_array_cols = NCOLS;
  extvector = extarray = 0;
  vector = new double[NVEC];
  memory->create(table, maxcracks, NCOLS, "peri/shale/crack/tips:table");
  array = table;
}

/* ---------------------------------------------------------------------- */

ComputePeriShaleCrackTips::~ComputePeriShaleCrackTips()
{
  delete[] vector;
  memory->destroy(table);
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleCrackTips::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
  auto *pair = PairPeriShale::find(lmp, fmt::format("Compute {}", style));
  link = (link_user > 0.0) ? link_user : 2.0 * pair->grid_spacing();
  branch = (branch_user > 0.0) ? branch_user : 4.0 * pair->horizon();
  if (!(link > 0.0)) error->all(FLERR, "Compute {}: give the link distance", style);
  last = -1;
}

/* ----------------------------------------------------------------------
   gather the damaged particles on rank 0, find the cracks, broadcast
------------------------------------------------------------------------- */

void ComputePeriShaleCrackTips::find()
{
  if (last == update->ntimestep) return;
  last = update->ntimestep;

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **x = atom->x;

  std::vector<double> mine;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !bonds->built()) continue;
    const double phi = bonds->damage(i, true);
    if (phi > threshold) mine.insert(mine.end(), {x[i][0], x[i][1], x[i][2]});
  }

  int n = mine.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int r = 0; r < nprocs; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<double> all(comm->me == 0 ? total : 0);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, 0,
              world);

  std::vector<double> out(NVEC + maxcracks * NCOLS, 0.0);
  if (comm->me == 0) {
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k + 2 < total; k += 3) pts.emplace_back(all[k], all[k + 1], all[k + 2]);
    const auto cracks = PeriShale::find_cracks(pts, link);
    out[0] = static_cast<double>(cracks.size());
    out[1] = static_cast<double>(pts.size());
    out[2] = cracks.empty() ? 0.0 : cracks.front().span;
    // extent of all damaged particles: the farthest crack tips in x, y, z
    for (int d = 0; d < 3; d++) {
      out[3 + 2 * d] = pts.empty() ? 0.0 : HUGE_VAL;
      out[4 + 2 * d] = pts.empty() ? 0.0 : -HUGE_VAL;
    }
    for (const auto &p : pts)
      for (int d = 0; d < 3; d++) {
        out[3 + 2 * d] = std::min(out[3 + 2 * d], p[d]);
        out[4 + 2 * d] = std::max(out[4 + 2 * d], p[d]);
      }
    for (std::size_t c = 0; c < cracks.size() && static_cast<int>(c) < maxcracks; c++) {
      double *row = &out[NVEC + c * NCOLS];
      row[0] = cracks[c].npoints;
      for (int d = 0; d < 3; d++) {
        row[1 + d] = cracks[c].tip1[d];
        row[4 + d] = cracks[c].tip2[d];
      }
      row[7] = cracks[c].span;
      out[2] = std::max(out[2], cracks[c].span);
    }
    bool branched = false;
    for (const auto &c : cracks) branched = branched || (c.width > branch);
    const double now = update->atime + (update->ntimestep - update->atimestep) * update->dt;
    if (branched && first_branch < 0.0) first_branch = now;
    out[9] = first_branch;
  }
  MPI_Bcast(out.data(), out.size(), MPI_DOUBLE, 0, world);
  for (int k = 0; k < NVEC; k++) vector[k] = out[k];
  for (int c = 0; c < maxcracks; c++)
    for (int k = 0; k < NCOLS; k++) table[c][k] = out[NVEC + c * NCOLS + k];
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleCrackTips::compute_vector()
{
  invoked_vector = update->ntimestep;
  find();
}

void ComputePeriShaleCrackTips::compute_array()
{
  invoked_array = update->ntimestep;
  find();
}
