/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_nofail.h"

#include "atom.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "peri_shale_family_shaper.h"

#include <vector>

using namespace LAMMPS_NS;

PeriShaleNoFail::~PeriShaleNoFail()
{
  memory->destroy(flags);
}

void PeriShaleNoFail::grow(int nmax)
{
  memory->grow(flags, nmax, "peri/shale:nofail");
  for (int i = nslots; i < nmax; i++) flags[i] = 0;
  if (nmax > nslots) nslots = nmax;
}

int PeriShaleNoFail::collect()
{
  std::vector<const int *> zones;
  for (auto *f : modify->get_fix_list())
    if (auto *shaper = dynamic_cast<PeriShaleFamilyShaper *>(f))
      if (const int *z = shaper->zone_flags()) zones.push_back(z);
  int local = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    int flag = 0;
    for (const int *z : zones) flag |= z[i];
    flags[i] = flag;
    local |= flag;
  }
  MPI_Allreduce(&local, &active, 1, MPI_INT, MPI_MAX, world);
  return active;
}

void PeriShaleNoFail::clear_ghosts()
{
  const int nall = atom->nlocal + atom->nghost;
  for (int i = atom->nlocal; i < nall; i++) flags[i] = 0;
}
