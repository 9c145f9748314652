/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "compute_peri_shale_damage_atom.h"

#include "atom.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "memory.h"
#include "modify.h"
#include "peri_shale_physics.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

ComputePeriShaleDamageAtom::ComputePeriShaleDamageAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), values(nullptr), bonds(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute {} takes no arguments after the group", style);
  peratom_flag = 1;
  size_peratom_cols = 3;
}

/* ---------------------------------------------------------------------- */

ComputePeriShaleDamageAtom::~ComputePeriShaleDamageAtom()
{
  memory->destroy(values);
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleDamageAtom::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleDamageAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, 3, "peri/shale/damage/atom:values");
    array_atom = values;
  }

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *vfamily = bonds->family_volume();
  const double *vprecut = bonds->precut_volume();

  for (int i = 0; i < nlocal; i++) {
    values[i][0] = values[i][1] = values[i][2] = 0.0;
    if (!(mask[i] & groupbit) || !bonds->built()) continue;
    int nintact = 0;
    const double vintact = bonds->intact_volume(i, &nintact);
    values[i][0] = PeriShale::damage(vintact, vfamily[i]);
    values[i][1] = nintact;
    // damage grown during the runs: without the bonds the pre-cracks removed
    values[i][2] = PeriShale::damage(vintact, vfamily[i] - vprecut[i]);
  }
}

/* ---------------------------------------------------------------------- */

double ComputePeriShaleDamageAtom::memory_usage()
{
  return 3.0 * nmax * sizeof(double);
}
