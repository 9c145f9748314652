/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "compute_peri_shale_bonds.h"

#include "atom.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NVALUES = 6;

/* ---------------------------------------------------------------------- */

ComputePeriShaleBonds::ComputePeriShaleBonds(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bonds(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute {} takes no arguments after the group", style);
  vector_flag = 1;
  size_vector = NVALUES;
  extvector = 0;
  vector = new double[NVALUES];
}

/* ---------------------------------------------------------------------- */

ComputePeriShaleBonds::~ComputePeriShaleBonds()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleBonds::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
}

/* ----------------------------------------------------------------------
   every bond is stored at both ends: count ends of group atoms, halve
------------------------------------------------------------------------- */

void ComputePeriShaleBonds::compute_vector()
{
  invoked_vector = update->ntimestep;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *npartner = bonds->npartner_of();
  const int *nbroken = bonds->nbroken_of();

  bigint ends[2] = {0, 0}, all[2] = {0, 0};
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    ends[0] += npartner[i] - nbroken[i];
    ends[1] += nbroken[i];
  }
  MPI_Allreduce(ends, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  const double intact = 0.5 * all[0], broken = 0.5 * all[1];
  vector[0] = intact;
  vector[1] = broken;
  vector[2] = intact + broken;
  vector[3] = (intact + broken > 0.0) ? broken / (intact + broken) : 0.0;
  vector[4] = static_cast<double>(bonds->lost_bonds());
  // (the same value as compute peri/shale/energy's third, without its
  // pass over every bond: what a frequent crack log should use)
  vector[5] = bonds->dissipated_energy();
}
