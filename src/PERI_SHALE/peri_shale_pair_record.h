/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The restart record of pair peri/shale: its settings, materials, type
   map, interfaces and plies as one tagged record (peri_shale_record.h),
   and the reader of the layouts before it (1 to 3: numbers in a fixed
   order, read from the file one by one), which gives the same record. The
   pair style writes and applies the record; this file knows the layouts.
   No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PAIR_RECORD_H
#define LMP_PERI_SHALE_PAIR_RECORD_H

#include "peri_shale_record.h"

#include <cstddef>
#include <functional>

namespace PeriShale {

// reads count items of size bytes into ptr from the file, in order (an
// error stops the run)
using ReadItems = std::function<void(void *ptr, std::size_t size, std::size_t count)>;

// Layouts 1 to 3 of the pair's restart data, after its first number (the
// horizon) was read, for a body of ntypes types: the record the tagged
// layout holds. Throws std::invalid_argument for numbers out of range.
Record read_pair_layouts_1_to_3(double horizon, int ntypes, const ReadItems &read);

// The layout number of the pair's restart data a record stands for (the
// tagged layout), and the newest of the old ones
constexpr int PAIR_RECORD_LAYOUT = 4;

}    // namespace PeriShale

#endif
