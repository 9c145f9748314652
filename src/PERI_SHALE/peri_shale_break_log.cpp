/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_break_log.h"

#include <algorithm>

using namespace LAMMPS_NS;

void PeriShaleBreakLog::add(const Record &r)
{
#if defined(_OPENMP)
#pragma omp critical(peri_shale_break_log)
#endif
  records.push_back(r);
}

std::vector<PeriShaleBreakLog::Record> PeriShaleBreakLog::take()
{
  std::vector<Record> out;
  out.swap(records);
  std::sort(out.begin(), out.end(), [](const Record &a, const Record &b) {
    return (a.id1 != b.id1) ? a.id1 < b.id1 : a.id2 < b.id2;
  });
  return out;
}
