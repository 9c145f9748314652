/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "compute_peri_shale_energy.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_numerics.h"
#include "update.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

static constexpr int NVALUES = 5;

/* ----------------------------------------------------------------------
   compute ID group peri/shale/energy [work fix-ID ...]
------------------------------------------------------------------------- */

ComputePeriShaleEnergy::ComputePeriShaleEnergy(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bonds(nullptr), pair(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "work") == 0) {
      if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "compute peri/shale/energy work", error);
      iarg++;
      while (iarg < narg && strcmp(arg[iarg], "work") != 0) work_fix_ids.emplace_back(arg[iarg++]);
    } else {
      error->all(FLERR, "Unknown compute {} keyword {} (expected work)", style, arg[iarg]);
    }
  }
  scalar_flag = vector_flag = 1;
  size_vector = NVALUES;
  extscalar = 0;
  extvector = 0;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

ComputePeriShaleEnergy::~ComputePeriShaleEnergy()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleEnergy::init()
{
  pair = PairPeriShale::find(lmp, fmt::format("Compute {}", style));
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
  for (const auto &id : work_fix_ids) {
    Fix *f = modify->get_fix_by_id(id);
    if (!f) error->all(FLERR, "Compute {}: work fix {} does not exist", style, id);
    if (!f->vector_flag || f->size_vector < 4 ||
        !(utils::strmatch(f->style, "^peri/shale/load") ||
          utils::strmatch(f->style, "^peri/shale/fluid")))
      error->all(FLERR,
                 "Compute {}: fix {} does not report work (needs a peri/shale/load or "
                 "peri/shale/fluid fix)",
                 style, id);
  }
}

/* ---------------------------------------------------------------------- */

double ComputePeriShaleEnergy::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  compute_vector();
  scalar = vector[4];
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleEnergy::compute_vector()
{
  invoked_vector = update->ntimestep;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double *vfrac = atom->vfrac;
  const double *rmass = atom->rmass;
  double **x = atom->x;
  double **v = atom->v;
  const int *npartner = bonds->npartner_of();
  const PeriShale::EntryConstants &cst = bonds->constants();
  int *const *jlocal = bonds->current_partner_index("Compute peri/shale/energy");
  double *const *gfac = bonds->bond_factor();             // anisotropic plies (else nullptr)
  double *const *kap = bonds->peak_stretch();             // softening damage (else nullptr)
  double *const *sbk = bonds->bond_breaking_stretch();    // per-entry stretches (else nullptr)
  const PeriShale::BondModel &model = pair->bond_model();
  const double inv_h = pair->inv_thickness();

  // particle i's kinetic energy, then its halves of its bonds' energies,
  // added to ke and pe in that order
  auto particle = [&](int i, double &ke, double &pe) {
    if (!(mask[i] & groupbit)) return;
    const double ai = vfrac[i] * inv_h;
    ke += 0.5 * rmass[i] * ai * (v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2]);
    if (!bonds->built()) return;
    if (model.state_based()) {
      // (the state-based model: the particle's energy density, whole)
      pe += pair->state_energy_density(i, jlocal) * ai;
      return;
    }
    for (int k = 0; k < npartner[i]; k++) {
      const int j = jlocal[i][k];
      if (j < 0) continue;
      // each bond is shared by its two ends: half of its energy to each
      const double dx = x[j][0] - x[i][0], dy = x[j][1] - x[i][1], dz = x[j][2] - x[i][2];
      const double r = sqrt(dx * dx + dy * dy + dz * dz);
      const double g = gfac ? gfac[i][k] : 1.0;
      // (a softened bond stores its secant's energy)
      double soft = 1.0;
      if (kap && kap[i][k] > 0.0) {
        const double s0 = sbk ? sbk[i][k] : model.softening_onset(type[i], type[j]);
        const double s1 = sbk ? model.entry_softening_end(type[i], type[j], s0)
                              : model.softening_end(type[i], type[j]);
        soft = PeriShale::softening_factor(s0, s1, kap[i][k]);
      }
      pe += 0.5 * pair->bond_energy(type[i], type[j], r, cst.xi(i, k), g) * soft * ai * vfrac[j] *
          inv_h;
    }
  };
  double local[2] = {0.0, 0.0}, all[2] = {0.0, 0.0};
  const int nthreads = comm->nthreads;
  if (nthreads <= 1 || nlocal < 4096) {
    // (one thread: the particles' terms in their order, one sum)
    for (int i = 0; i < nlocal; i++) particle(i, local[0], local[1]);
  } else {
    // (the OpenMP style's threads: each sums a fixed range of particles, the
    // ranges' sums are added in their order; the same bits for a given
    // number of threads, within round-off of one thread's, as the sums of
    // several MPI ranks are)
    std::vector<double> part(2 * nthreads, 0.0);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) schedule(static, 1)
#endif
    for (int t = 0; t < nthreads; t++) {
      const int from = PeriShale::share_begin(nlocal, t, nthreads);
      const int to = PeriShale::share_begin(nlocal, t + 1, nthreads);
      double ke = 0.0, pe = 0.0;
      for (int i = from; i < to; i++) particle(i, ke, pe);
      part[2 * t] = ke;
      part[2 * t + 1] = pe;
    }
    for (int t = 0; t < nthreads; t++) {
      local[0] += part[2 * t];
      local[1] += part[2 * t + 1];
    }
  }
  (void) tag;
  MPI_Allreduce(local, all, 2, MPI_DOUBLE, MPI_SUM, world);

  double work = 0.0;
  for (const auto &id : work_fix_ids) {
    Fix *f = modify->get_fix_by_id(id);
    // (the work: element 4 of a load fix's vector, 5 of a fluid fix's)
    if (f) work += f->compute_vector(utils::strmatch(f->style, "^peri/shale/fluid") ? 4 : 3);
  }

  vector[0] = all[0];
  vector[1] = all[1];
  vector[2] = bonds->dissipated_energy();
  vector[3] = work;
  vector[4] = vector[0] + vector[1] + vector[2] - vector[3];
}
