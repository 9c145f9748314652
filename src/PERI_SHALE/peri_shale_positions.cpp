/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Particle positions against LAMMPS's rounding and against a blow-up (see
   peri_shale_positions.h).
------------------------------------------------------------------------- */

#include "peri_shale_positions.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "peri_shale_numerics.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   positions across LAMMPS's rounding of them: kept where nothing of
   LAMMPS can have rounded them yet, put back before the neighbor lists are
   built
------------------------------------------------------------------------- */

void PeriShalePositions::keep(double *const *xkeep)
{
  double **x = atom->x;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++) xkeep[i][d] = x[i][d];
  kept = 1;
}

bigint PeriShalePositions::restore(double *const *xkeep, bool at_setup, bool built)
{
  // (kept positions are those of the particles until the next step moves
  // them, see post_integrate())
  if (!kept) return 0;
  kept = 0;
  double **x = atom->x;
  bigint n = 0, all = 0, nmoved = 0, allmoved = 0;
  // the largest real move since the positions were kept, and its atom
  struct {
    double d;
    int id;
  } moved{0.0, 0}, worst{0.0, 0};
  for (int i = 0; i < atom->nlocal; i++) {
    bool differs = false, within = true;
    double d2 = 0.0;
    for (int d = 0; d < 3; d++) {
      const double was = xkeep[i][d];
      if (x[i][d] == was) continue;
      differs = true;
      // a box-fraction round trip moves a coordinate by a few ulps of the
      // box's coordinates: put back. Anything else (displace_atoms, set,
      // change_box with remap, a periodic wrap) is real and stays; a wrap
      // across a periodic boundary is no move
      double delta = x[i][d] - was;
      const double scale =
          std::fabs(domain->boxlo[d]) + std::fabs(domain->boxhi[d]) + std::fabs(was);
      if (std::fabs(delta) <= PeriShale::position_rounding(scale)) continue;
      within = false;
      if (domain->periodicity[d]) {
        const double prd = domain->prd[d];
        delta -= std::nearbyint(delta / prd) * prd;
        if (std::fabs(delta) <= PeriShale::position_rounding(scale + prd)) delta = 0.0;
      }
      d2 += delta * delta;
    }
    if (differs && within) {
      for (int d = 0; d < 3; d++) x[i][d] = xkeep[i][d];
      n++;
    } else if (d2 > 0.0 && std::isfinite(d2)) {
      nmoved++;
      if (std::sqrt(d2) > moved.d) moved = {std::sqrt(d2), static_cast<int>(atom->tag[i])};
    }
  }
  MPI_Allreduce(&n, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  // the ghosts were made from the rounded positions
  if (all) comm->forward_comm();
  if (!at_setup || !built) return all;
  // say what moved between the runs (displace_atoms, set, change_box with
  // remap: the bonds stretch with them; on shrink-wrapped boundaries even a
  // change_box that keeps the box size moves the particles, by LAMMPS's
  // margin of the wrapped box)
  MPI_Allreduce(&nmoved, &allmoved, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&moved, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  if (allmoved && comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: {} particles moved since the last run (largest move {:.6g} m, "
                   "atom {}); their bonds stretch with them\n",
                   allmoved, worst.d, worst.id);
  return all;
}

/* ----------------------------------------------------------------------
   a particle far from its reference position means the run has blown up:
   stop before LAMMPS grows a shrink-wrapped box (and its bins) without end
------------------------------------------------------------------------- */

void PeriShalePositions::check_runaway(double factor, double size) const
{
  if (!(factor > 0.0)) return;
  const double limit = factor * size;
  double **x = atom->x;
  double **x0 = atom->x0;
  const imageint *image = atom->image;
  const tagint *tag = atom->tag;
  double worst[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double d2 = (xu[0] - x0[i][0]) * (xu[0] - x0[i][0]) +
        (xu[1] - x0[i][1]) * (xu[1] - x0[i][1]) + (xu[2] - x0[i][2]) * (xu[2] - x0[i][2]);
    if (!(d2 <= worst[0])) {    // (a NaN is the worst)
      worst[0] = std::isfinite(d2) ? d2 : HUGE_VAL;
      worst[1] = static_cast<double>(tag[i]);
    }
  }
  // the largest displacement and (on ties, the larger) particle ID
  MPI_Allreduce(&worst[0], &all[0], 1, MPI_DOUBLE, MPI_MAX, world);
  if (all[0] <= limit * limit) return;
  double mine = (worst[0] == all[0]) ? worst[1] : -1.0;
  MPI_Allreduce(&mine, &all[1], 1, MPI_DOUBLE, MPI_MAX, world);
  error->all(FLERR,
             "Pair peri/shale: particle {} is {:.4g} m from its reference position, more "
             "than {} x the size of the body ({:.4g} m): the run has blown up. Check the "
             "time step against the stable one, the units of the material (si: E in Pa, "
             "not GPa) and the loads; pair_style keyword 'runaway' sets the limit",
             static_cast<bigint>(all[1]), std::isfinite(all[0]) ? sqrt(all[0]) : all[0], factor,
             size);
}
