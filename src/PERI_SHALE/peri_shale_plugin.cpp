/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Plugin entry point: registers every style of the package, the internal
   bond fix included, with a LAMMPS built with the PLUGIN package.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"

#include "version.h"

#include "compute_peri_shale_bonds.h"
#include "compute_peri_shale_broken_local.h"
#include "compute_peri_shale_crack_tips.h"
#include "compute_peri_shale_damage_atom.h"
#include "compute_peri_shale_energy.h"
#include "compute_peri_shale_strain_atom.h"
#include "fix_peri_shale_bonds.h"
#include "fix_peri_shale_crack.h"
#include "fix_peri_shale_load.h"
#include "fix_peri_shale_timestep.h"
#include "pair_peri_shale.h"

using namespace LAMMPS_NS;

template <class T> static Pair *make_pair(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T> static Fix *make_fix(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

template <class T> static Compute *make_compute(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

static void register_one(lammpsplugin_regfunc regfunc, void *lmp, void *handle, const char *kind,
                         const char *name, const char *info, lammpsplugin_factory1 *f1,
                         lammpsplugin_factory2 *f2)
{
  lammpsplugin_t plugin;
  plugin.version = LAMMPS_VERSION;
  plugin.style = kind;
  plugin.name = name;
  plugin.info = info;
  plugin.author = "PERI_SHALE developers";
  if (f1) plugin.creator.v1 = (lammpsplugin_factory1 *) f1;
  if (f2) plugin.creator.v2 = (lammpsplugin_factory2 *) f2;
  plugin.handle = handle;
  (*regfunc)(&plugin, lmp);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  register_one(reg, lmp, handle, "pair", "peri/shale", "bond-based peridynamics for layered rock",
               (lammpsplugin_factory1 *) &make_pair<PairPeriShale>, nullptr);
  register_one(reg, lmp, handle, "fix", FixPeriShaleBonds::ID,
               "peri/shale bond families (internal)", nullptr,
               (lammpsplugin_factory2 *) &make_fix<FixPeriShaleBonds>);
  register_one(reg, lmp, handle, "fix", "peri/shale/crack", "peri/shale pre-existing cracks",
               nullptr, (lammpsplugin_factory2 *) &make_fix<FixPeriShaleCrack>);
  register_one(reg, lmp, handle, "fix", "peri/shale/load", "peri/shale boundary traction", nullptr,
               (lammpsplugin_factory2 *) &make_fix<FixPeriShaleLoad>);
  register_one(reg, lmp, handle, "fix", "peri/shale/timestep", "peri/shale stable time step",
               nullptr, (lammpsplugin_factory2 *) &make_fix<FixPeriShaleTimestep>);
  register_one(reg, lmp, handle, "compute", "peri/shale/damage/atom", "peri/shale damage per atom",
               nullptr, (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleDamageAtom>);
  register_one(reg, lmp, handle, "compute", "peri/shale/crack/tips", "peri/shale crack tips",
               nullptr, (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleCrackTips>);
  register_one(reg, lmp, handle, "compute", "peri/shale/broken/local",
               "peri/shale bonds broken since the last output", nullptr,
               (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleBrokenLocal>);
  register_one(reg, lmp, handle, "compute", "peri/shale/bonds", "peri/shale bond counts", nullptr,
               (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleBonds>);
  register_one(reg, lmp, handle, "compute", "peri/shale/strain/atom", "peri/shale strain, stress",
               nullptr, (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleStrainAtom>);
  register_one(reg, lmp, handle, "compute", "peri/shale/energy", "peri/shale energy balance",
               nullptr, (lammpsplugin_factory2 *) &make_compute<ComputePeriShaleEnergy>);
}
