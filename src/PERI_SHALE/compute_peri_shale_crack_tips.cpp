/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   compute ID group peri/shale/crack/tips keyword value ...
     threshold phi   damage above which a particle belongs to a crack (0.35)
     link L          particles closer than L are in the same crack (m; 2 dx)
     max N           number of cracks reported, largest first (10)
     branch W        a crack wider than W has branched (m; 4 horizons)
     spur L          a branch is a tip farther than L along the crack from
                     the rest of it; cracks shorter than L have no tips
                     (m; 1.5 horizons)
     window T        tip speeds over the last T (s; 0: since the previous
                     evaluation)
     track D         a tip is the same tip as one of the previous evaluation
                     closer than D (m; 10 horizons)
     maxtips N       number of tips reported (local array; 64)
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

#include <algorithm>
#include <cmath>
#include <cstring>
#include <tuple>

using namespace LAMMPS_NS;

static constexpr int NCOLS = 8;
static constexpr int NVEC = 13;
static constexpr int NTIPCOLS = 6;

/* ---------------------------------------------------------------------- */

ComputePeriShaleCrackTips::ComputePeriShaleCrackTips(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), threshold(0.35), link_user(0.0), link(0.0), branch_user(0.0),
    branch(0.0), spur_user(0.0), spur(0.0), track_user(0.0), track(0.0), tip_radius(0.0),
    first_branch(-1.0), first_third_tip(-1.0), maxcracks(10), maxtips(64), table(nullptr),
    tiptable(nullptr), ntips(0), window(0.0), last(-1), bonds(nullptr)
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
    } else if (strcmp(arg[iarg], "spur") == 0) {
      spur_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(spur_user > 0.0))
        error->all(FLERR, "Compute {} spur must be > 0 (m), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "track") == 0) {
      track_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(track_user > 0.0))
        error->all(FLERR, "Compute {} track must be > 0 (m), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "window") == 0) {
      window = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (window < 0.0)
        error->all(FLERR, "Compute {} window must be >= 0 (s), got {}", style, arg[iarg + 1]);
    } else if (strcmp(arg[iarg], "maxtips") == 0) {
      maxtips = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxtips < 2) error->all(FLERR, "Compute {} maxtips must be >= 2, got {}", style, maxtips);
    } else if (strcmp(arg[iarg], "max") == 0) {
      maxcracks = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (maxcracks < 1) error->all(FLERR, "Compute {} max must be >= 1, got {}", style, maxcracks);
    } else {
      error->all(FLERR,
                 "Unknown compute {} keyword {} (expected threshold, link, branch, spur, track, "
                 "window, max, maxtips)",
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
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NTIPCOLS;
  memory->create(tiptable, maxtips, NTIPCOLS, "peri/shale/crack/tips:tiptable");
  array_local = tiptable;
}

/* ---------------------------------------------------------------------- */

ComputePeriShaleCrackTips::~ComputePeriShaleCrackTips()
{
  delete[] vector;
  memory->destroy(table);
  memory->destroy(tiptable);
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleCrackTips::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
  auto *pair = PairPeriShale::find(lmp, fmt::format("Compute {}", style));
  link = (link_user > 0.0) ? link_user : 2.0 * pair->grid_spacing();
  branch = (branch_user > 0.0) ? branch_user : 4.0 * pair->horizon();
  spur = (spur_user > 0.0) ? spur_user : 1.5 * pair->horizon();
  track = (track_user > 0.0) ? track_user : 10.0 * pair->horizon();
  tip_radius = pair->horizon();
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
    // one canonical order of the points (positions are the same on every
    // decomposition, the order they arrive in is not): the grouping, the
    // order of equal-sized cracks and the paths along a crack, whose
    // floating-point lengths depend on the order ties are met in, are then
    // the same on any number of ranks
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector3d &a, const Eigen::Vector3d &b) {
      return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
    });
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

    // every branch's tip, crack by crack (largest first), with its speed
    // from the tips of the previous evaluation
    std::vector<Eigen::Vector3d> tipx;
    std::vector<double> tipcrack, tiplength;
    bool third = false;
    for (std::size_t c = 0; c < cracks.size(); c++) {
      const int room = maxtips - static_cast<int>(tipx.size());
      if (room <= 0) break;
      std::vector<Eigen::Vector3d> members;
      for (int i : cracks[c].members) members.push_back(pts[i]);
      const auto tips = PeriShale::crack_branch_tips(members, link, spur, room, tip_radius);
      // a damage spot shorter than a branch is not a crack with tips
      if (tips.empty() || !(tips.front().length > spur)) continue;
      third = third || tips.size() > 2;
      for (const auto &t : tips) {
        tipx.push_back(t.x);
        tipcrack.push_back(static_cast<double>(c + 1));
        tiplength.push_back(t.length);
      }
    }
    // tracks: each tip continues the track of the earlier tip it matches;
    // speed over the oldest position of its track within the window (the
    // previous evaluation with window 0)
    std::vector<Eigen::Vector3d> before;
    for (const auto &t : tracks) before.emplace_back(t.back()[1], t.back()[2], t.back()[3]);
    const auto match = PeriShale::match_tips(before, tipx, track);
    ntips = static_cast<int>(tipx.size());
    double fastest = 0.0;
    decltype(tracks) next(ntips);
    for (int k = 0; k < ntips; k++) {
      if (match[k] >= 0) next[k] = tracks[match[k]];
      next[k].push_back({now, tipx[k][0], tipx[k][1], tipx[k][2]});
      // drop what lies before the window (keep one point at or before it)
      auto &tr = next[k];
      while (tr.size() > 2 && tr[1][0] <= now - window) tr.erase(tr.begin());
      double speed = -1.0;
      if (tr.size() > 1 && now > tr.front()[0]) {
        const Eigen::Vector3d x0(tr.front()[1], tr.front()[2], tr.front()[3]);
        speed = (tipx[k] - x0).norm() / (now - tr.front()[0]);
      }
      tiptable[k][0] = tipcrack[k];
      for (int d = 0; d < 3; d++) tiptable[k][1 + d] = tipx[k][d];
      tiptable[k][4] = speed;
      tiptable[k][5] = tiplength[k];
      fastest = std::max(fastest, speed);
    }
    tracks.swap(next);
    if (third && first_third_tip < 0.0) first_third_tip = now;
    out[10] = ntips;
    out[11] = fastest;
    out[12] = first_third_tip;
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

void ComputePeriShaleCrackTips::compute_local()
{
  invoked_local = update->ntimestep;
  find();
  size_local_rows = (comm->me == 0) ? ntips : 0;
}

double ComputePeriShaleCrackTips::memory_usage()
{
  double bytes = sizeof(double) * (maxcracks * NCOLS + maxtips * NTIPCOLS);
  for (const auto &t : tracks) bytes += sizeof(double) * 4 * t.size();
  return bytes;
}
