/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BREAK_LOG_H
#define LMP_PERI_SHALE_BREAK_LOG_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

// The log of broken bonds behind compute peri/shale/broken/local: one record
// per bond, kept by the rank that owns its end of the smaller ID. The
// kernel's exact rows add records (threads of peri/shale/omp too); the
// compute takes them, sorted by their IDs, so that their order depends on
// neither threads nor ranks. Off unless a compute asked for it.
class PeriShaleBreakLog {
 public:
  // the two IDs, the time (s), the midpoint (m), the stretch at which it
  // broke, whether it was lost (stretched beyond the reach) rather than
  // broken, and the mask of the first particle
  struct Record {
    tagint id1, id2;
    double time;
    double x[3];
    double stretch;
    int lost;
    int mask1;
  };
  bool on = false;
  // (thread-safe)
  void add(const Record &r);
  // the records since the last call, in the order of their IDs
  std::vector<Record> take();
  double memory_usage() const { return records.capacity() * sizeof(Record); }

 private:
  std::vector<Record> records;
};

}    // namespace LAMMPS_NS

#endif
