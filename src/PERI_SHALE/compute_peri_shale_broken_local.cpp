/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "compute_peri_shale_broken_local.h"

#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NCOLS = 8;

/* ---------------------------------------------------------------------- */

ComputePeriShaleBrokenLocal::ComputePeriShaleBrokenLocal(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), bonds(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute {} takes no arguments after the group", style);
  local_flag = 1;
  size_local_rows = 0;
  size_local_cols = NCOLS;
}

ComputePeriShaleBrokenLocal::~ComputePeriShaleBrokenLocal()
{
  // (the bond fix, if it is still there: LAMMPS deletes fixes before
  // computes when it is cleared)
  for (auto *f : modify->get_fix_by_style(FixPeriShaleBonds::ID))
    if (auto *b = dynamic_cast<FixPeriShaleBonds *>(f)) b->set_break_log(false);
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleBrokenLocal::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
  if (modify->get_compute_by_style("^peri/shale/broken/local$").size() > 1)
    error->all(FLERR,
               "Compute {} {}: only one compute peri/shale/broken/local may exist (each takes "
               "the bonds broken since it was last invoked)",
               style, id);
  bonds->set_break_log(true);
}

// (the log starts with the first run after the compute was defined)
void ComputePeriShaleBrokenLocal::setup()
{
  bonds->set_break_log(true);
}

/* ----------------------------------------------------------------------
   this rank's records since the last invocation, of bonds whose first
   particle (the end of the smaller ID) is in the group
------------------------------------------------------------------------- */

void ComputePeriShaleBrokenLocal::compute_local()
{
  invoked_local = update->ntimestep;
  const auto log = bonds->take_break_log();
  rows.clear();
  for (const auto &b : log) {
    if (!(b.mask1 & groupbit)) continue;
    rows.insert(rows.end(),
                {static_cast<double>(b.id1), static_cast<double>(b.id2), b.time, b.x[0], b.x[1],
                 b.x[2], b.stretch, static_cast<double>(b.lost)});
  }
  size_local_rows = static_cast<int>(rows.size() / NCOLS);
  rowp.resize(size_local_rows + 1);
  for (int r = 0; r < size_local_rows; r++) rowp[r] = rows.data() + NCOLS * r;
  array_local = rowp.data();
}

double ComputePeriShaleBrokenLocal::memory_usage()
{
  return rows.capacity() * sizeof(double) + rowp.capacity() * sizeof(double *);
}
