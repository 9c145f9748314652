/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_ply_rows.h"

#include "memory.h"

#include <algorithm>

using namespace LAMMPS_NS;

PeriShalePlyRows::~PeriShalePlyRows()
{
  memory->destroy(g);
  memory->destroy(s);
  memory->destroy(smin);
}

void PeriShalePlyRows::ensure(int nrows, int nwidth)
{
  if (rows >= nrows && width == nwidth) return;
  memory->destroy(g);
  memory->destroy(s);
  memory->destroy(smin);
  rows = std::max(nrows, 1);
  width = nwidth;
  memory->create(g, rows, width, "peri/shale:gbond");
  memory->create(s, rows, width, "peri/shale:sbond");
  memory->create(smin, rows, "peri/shale:smin_row");
}

double PeriShalePlyRows::memory_usage() const
{
  return static_cast<double>(rows) * (width * 2.0 + 1.0) * sizeof(double);
}
