/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Checks of the bond rows against the particles (see
   peri_shale_bond_checks.h).
------------------------------------------------------------------------- */

#include "peri_shale_bond_checks.h"

#include "peri_shale_entry_constants.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_geometry.h"
#include "peri_shale_numerics.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   the number of particles found bad on all ranks, and the example of the
   lowest rank that has one on every rank
------------------------------------------------------------------------- */

bigint PeriShaleBondChecks::count_with_example(bigint bad, double *example, int n) const
{
  bigint all = 0;
  MPI_Allreduce(&bad, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (!all) return 0;
  int rank = bad ? comm->me : comm->nprocs, first = 0;
  MPI_Allreduce(&rank, &first, 1, MPI_INT, MPI_MIN, world);
  MPI_Bcast(example, n, MPI_DOUBLE, first, world);
  return all;
}

/* ----------------------------------------------------------------------
   every intact entry's reference length against its particles' reference
   positions (atom IDs or reference positions changed after the build)
------------------------------------------------------------------------- */

void PeriShaleBondChecks::consistency(const PeriShaleRowsView &v) const
{
  const int nlocal = atom->nlocal;
  double **x0 = atom->x0;
  const tagint *tag = atom->tag;
  bigint bad = 0, allbad = 0;
  double example[4] = {0.0, 0.0, 0.0, 0.0};
  // (on the OpenMP style's threads: each a range of particles in order, its
  // count and its first mismatch; the first of the first thread that has
  // one is the one-thread loop's first)
  const int nthreads = comm->nthreads;
  const int nparts = (nthreads > 1 && nlocal > 4096) ? nthreads : 1;
  std::vector<bigint> nbad(nparts, 0);
  std::vector<double> first(4 * nparts, 0.0);
  const int *periodicity = domain->periodicity;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nparts) if (nparts > 1) schedule(static, 1)
#endif
  for (int t = 0; t < nparts; t++) {
    const int from = PeriShale::share_begin(nlocal, t, nparts);
    const int to = PeriShale::share_begin(nlocal, t + 1, nparts);
    for (int i = from; i < to; i++)
      for (int k = 0; k < v.npartner[i]; k++) {
        const int j = v.link[i][k];
        if (j < 0) continue;
        double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
        PeriShale::periodic_minimum_image(d, v.ref_prd, periodicity);
        const double r = PeriShale::bond_vector_length(d);
        const double xi = v.constants->xi(i, k);
        if (fabs(r - xi) > 1.0e-9 * xi) {
          if (!nbad[t]) {
            first[4 * t] = static_cast<double>(tag[i]);
            first[4 * t + 1] = static_cast<double>(v.tag0[j]);
            first[4 * t + 2] = xi;
            first[4 * t + 3] = r;
          }
          nbad[t]++;
        }
      }
  }
  for (int t = 0; t < nparts; t++) {
    if (nbad[t] && !bad)
      for (int c = 0; c < 4; c++) example[c] = first[4 * t + c];
    bad += nbad[t];
  }
  allbad = count_with_example(bad, example, 4);
  if (!allbad) return;
  error->all(FLERR,
             "Pair peri/shale: {} bond ends no longer match their particles' reference "
             "positions (e.g. particles {} and {}: bond length {:.6g} m, reference positions "
             "{:.6g} m apart); atom IDs or reference positions were changed after the bonds "
             "were built",
             allbad, static_cast<bigint>(example[0]), static_cast<bigint>(example[1]), example[2],
             example[3]);
}

/* ----------------------------------------------------------------------
   the types and volumes the bonds were built with: a particle with bonds
   of a type without a material, partner volumes that changed
------------------------------------------------------------------------- */

void PeriShaleBondChecks::volumes(const PeriShaleRowsView &v) const
{
  const int nlocal = atom->nlocal;
  const double *vfrac = atom->vfrac;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  // a particle with intact bonds must still be of a type with a material
  // (set ... type to a NULL type after the first run broke all its bonds at
  // once, as if the material had no strength)
  tagint who = MAXTAGINT, whoall = MAXTAGINT;
  int whotype = 0;
  for (int i = 0; i < nlocal; i++)
    if (!v.model->forms_bonds(type[i]) && v.npartner[i] > v.nbroken[i] && tag[i] < who) {
      who = tag[i];
      whotype = type[i];
    }
  MPI_Allreduce(&who, &whoall, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (whoall != MAXTAGINT) {
    int t = (who == whoall) ? whotype : 0, tall = 0;
    MPI_Allreduce(&t, &tall, 1, MPI_INT, MPI_MAX, world);
    error->all(FLERR,
               "Pair peri/shale: particle {} has bonds but is now of type {}, which has no "
               "material (NULL in pair_coeff); a particle that forms bonds cannot change to a "
               "type without one after the first run (set types before it)",
               static_cast<bigint>(whoall), tall);
  }
  bigint bad = 0, allbad = 0;
  double example[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; i++) {
    if (v.npartner[i] == 0) continue;
    double sum = 0.0;
    bool all_there = true;
    for (int k = 0; k < v.npartner[i] && all_there; k++) {
      int j = v.link[i][k];
      if (j < 0) {
        // (a broken entry: its partner, if it is still within reach)
        j = (j == static_cast<int>(v.lost_partner)) ? -1 : atom->map(-j);
        if (j < 0) all_there = false;
      }
      if (j >= 0) sum += vfrac[j];
    }
    if (!all_there) continue;
    const double ref = v.vfamily[i] - v.vprecut[i];
    if (fabs(sum - ref) > 1.0e-9 * ref) {
      if (!bad) {
        example[0] = static_cast<double>(tag[i]);
        example[1] = ref;
        example[2] = sum;
      }
      bad++;
    }
  }
  allbad = count_with_example(bad, example, 3);
  if (!allbad) return;
  error->all(FLERR,
             "Pair peri/shale: the volumes of {} particles' bond partners changed since the "
             "bonds were built (e.g. particle {}: its partners' volumes summed to {:.6g} m^3 "
             "then and {:.6g} m^3 now); particle volumes are part of the bonds, set them "
             "before the first run",
             allbad, static_cast<bigint>(example[0]), example[1], example[2]);
}

/* ---------------------------------------------------------------------- */

bigint PeriShaleBondChecks::fragments(const PeriShaleRowsView &v, bigint reported,
                                      bool contact) const
{
  bigint nfree = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (v.npartner[i] > 0 && v.nbroken[i] == v.npartner[i]) nfree++;
  MPI_Allreduce(&nfree, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > reported && comm->me == 0)
    error->warning(FLERR,
                   "Pair peri/shale: {} of {} particles have lost every bond: the body has "
                   "fragmented (free particles move on unbonded{})",
                   all, atom->natoms, contact ? ", with contact" : "");
  return all;
}
