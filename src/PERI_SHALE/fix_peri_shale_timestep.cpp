/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   fix ID group peri/shale/timestep safety
------------------------------------------------------------------------- */

#include "fix_peri_shale_timestep.h"

#include "comm.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "integrate.h"
#include "modify.h"
#include "output.h"
#include "pair.h"
#include "update.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixPeriShaleTimestep::FixPeriShaleTimestep(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), safety(0.0), dtcrit(0.0), dt_set(-1.0)
{
  if (narg != 4) error->all(FLERR, "Fix {} takes one argument: the safety factor", style);
  safety = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(safety > 0.0) || safety > 1.0)
    error->all(FLERR, "Fix {} safety factor must be in (0, 1], got {}", style, arg[3]);
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 2;
  extscalar = 0;
  extvector = 0;
  global_freq = 1;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleTimestep::init()
{
  if (modify->get_fix_by_style(FixPeriShaleBonds::ID).empty())
    error->all(FLERR, "Fix {} requires pair style peri/shale", style);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleTimestep::apply(double dt_crit)
{
  dtcrit = dt_crit;
  if (!std::isfinite(dt_crit) || dt_crit <= 0.0) return;
  const double dt = safety * dt_crit;
  if (dt == update->dt) {
    dt_set = dt;
    return;
  }
  // a time step the user gave with the timestep command, that
  // this fix did not set itself is replaced: say so
  if (!update->dt_default && update->dt != dt_set && comm->me == 0)
    error->warning(FLERR,
                   "Fix {} {}: the time step {:.6g} s set by the timestep command "
                   "is replaced by {} x dt_crit = {:.6g} s; unfix {} to use your own",
                   style, id, update->dt, safety, dt, id);
  dt_set = dt;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  // (run_style respa: its levels' steps follow the new outer step)
  update->integrate->reset_dt();
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
  if (comm->me == 0)
    utils::logmesg(lmp, "PERI_SHALE fix {}: timestep set to {:.6g} s = {} x dt_crit\n", id, dt,
                   safety);
}

/* ----------------------------------------------------------------------
   1 = dt_crit (s), 2 = timestep in use (s)
------------------------------------------------------------------------- */

double FixPeriShaleTimestep::compute_vector(int n)
{
  return (n == 0) ? dtcrit : update->dt;
}
