/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The restart record of pair peri/shale: its settings, materials, type
   map, interfaces and plies as one tagged record (peri_shale_record.h),
   and the reader of the layouts before it (1 to 3: numbers in a fixed
   order, read from the file one by one), which gives the same record; the
   type tables (materials, type map, interfaces, plies) to and from a
   record. The pair style writes and applies the record; this file knows
   the layouts. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PAIR_RECORD_H
#define LMP_PERI_SHALE_PAIR_RECORD_H

#include "peri_shale_bond_model.h"
#include "peri_shale_material.h"
#include "peri_shale_pair_input.h"
#include "peri_shale_record.h"

#include <cstddef>
#include <functional>
#include <vector>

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

// The pair style's settings into the record (with the layout), and back
// (a setting missing from the record takes its default); throws
// std::invalid_argument for settings out of range. The time-step policy
// adds its own.
void put_settings(Record &r, const PairSettings &s);
void take_settings(const Record &r, PairSettings &s);

// The type tables of types 1..ntypes into the record: the materials, the
// type map (type_material[i]: the index of type i's material, -1 for
// NULL), and the model's interfaces and plies
void put_type_tables(Record &r, int ntypes, const std::vector<Material> &materials,
                     const std::vector<int> &type_material, const BondModel &model);

// And back: the materials, the type map (entries 1..ntypes) and the
// model's interfaces and plies from the record. Throws
// std::invalid_argument naming what does not fit (a corrupt section, a
// material that is not valid, tables of another number of types).
void take_type_tables(const Record &r, int ntypes, std::vector<Material> &materials,
                      std::vector<int> &type_material, BondModel &model);

}    // namespace PeriShale

#endif
