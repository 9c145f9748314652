/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The per-bond storage registry (see peri_shale_bond_store.h).
------------------------------------------------------------------------- */

#include "peri_shale_bond_store.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>

namespace PeriShale {

namespace {
  constexpr std::size_t ALIGN = 64;
}    // namespace

void BondStore::Free::operator()(void *p) const
{
  std::free(p);
}

template <class T>
void BondStore::Table<T>::resize(int rows, int cols, int keep_rows, int keep_cols)
{
  const std::size_t n = static_cast<std::size_t>(std::max(rows, 1)) * std::max(cols, 1);
  const std::size_t bytes = (n * sizeof(T) + ALIGN - 1) / ALIGN * ALIGN;
  void *p = std::aligned_alloc(ALIGN, bytes);
  if (!p) throw std::bad_alloc();
  // (entries not kept are 0: a new entry of the softening damage is an
  // undamaged bond)
  std::memset(p, 0, bytes);
  std::unique_ptr<T, Free> fresh(static_cast<T *>(p));
  keep_rows = std::min(keep_rows, rows);
  const int oldcols = ncomp;    // (the columns the table had)
  keep_cols = std::min({keep_cols, cols, oldcols});
  if (data && keep_rows > 0 && keep_cols > 0) {
    if (keep_cols == cols && cols == oldcols) {
      std::memcpy(fresh.get(), data.get(), sizeof(T) * keep_rows * static_cast<std::size_t>(cols));
    } else {
      for (int i = 0; i < keep_rows; i++)
        std::memcpy(fresh.get() + static_cast<std::size_t>(i) * cols,
                    data.get() + static_cast<std::size_t>(i) * oldcols, sizeof(T) * keep_cols);
    }
  }
  data = std::move(fresh);
  capacity = bytes;
  ncomp = cols;
  rowp.resize(std::max(rows, 1));
  for (int i = 0; i < std::max(rows, 1); i++)
    rowp[i] = data.get() + static_cast<std::size_t>(i) * cols;
}

template <class T>
int BondStore::add_entry(std::vector<Table<T>> &tables, const std::string &name, int flags)
{
  Table<T> t;
  t.name = name;
  t.flags = flags;
  t.ncomp = 0;
  t.on = !(flags & OPTIONAL);
  if (t.on) t.resize(nrows, nwidth, 0, 0);
  tables.push_back(std::move(t));
  return static_cast<int>(tables.size()) - 1;
}

template <class T> void BondStore::enable_table(Table<T> &t)
{
  if (t.on) return;
  t.on = true;
  if (t.entry) {
    t.ncomp = 0;
    t.resize(nrows, nwidth, 0, 0);
    return;
  }
  const int nc = t.ncomp;
  t.ncomp = 0;
  t.resize(nrows, nc, 0, 0);
  for (int i = 0; i < nrows; i++)
    for (int c = 0; c < nc; c++) t.rowp[i][c] = t.clear;
}

template <class T> void BondStore::disable_table(Table<T> &t)
{
  if (!t.on) return;
  t.on = false;
  t.data.reset();
  t.capacity = 0;
  std::vector<T *>().swap(t.rowp);
  // (an entry field's columns are the rows' width again when enabled)
  if (t.entry) t.ncomp = 0;
}

void BondStore::enable(int h)
{
  enable_table(doubles[h]);
}

void BondStore::enable_int(int h)
{
  enable_table(ints[h]);
}

void BondStore::disable(int h)
{
  disable_table(doubles[h]);
}

void BondStore::disable_int(int h)
{
  disable_table(ints[h]);
}

int BondStore::add_entry_int(const std::string &name, int flags)
{
  return add_entry(ints, name, flags);
}

int BondStore::add_entry_double(const std::string &name, int flags)
{
  return add_entry(doubles, name, flags);
}

int BondStore::add_row_int(const std::string &name, int flags, int clear)
{
  Table<int> t;
  t.name = name;
  t.flags = flags;
  t.entry = false;
  t.clear = clear;
  t.ncomp = 0;
  t.resize(nrows, 1, 0, 0);
  ints.push_back(std::move(t));
  const int h = static_cast<int>(ints.size()) - 1;
  order.push_back({true, h});
  for (int i = 0; i < nrows; i++) ints[h].rowp[i][0] = clear;
  return h;
}

int BondStore::add_row_double(const std::string &name, int flags, double clear, int ncomp)
{
  Table<double> t;
  t.name = name;
  t.flags = flags;
  t.entry = false;
  t.clear = clear;
  t.ncomp = ncomp;
  t.on = !(flags & OPTIONAL);
  doubles.push_back(std::move(t));
  const int h = static_cast<int>(doubles.size()) - 1;
  order.push_back({false, h});
  if (doubles[h].on) {
    doubles[h].ncomp = 0;
    doubles[h].resize(nrows, ncomp, 0, 0);
    for (int i = 0; i < nrows; i++)
      for (int c = 0; c < ncomp; c++) doubles[h].rowp[i][c] = clear;
  }
  return h;
}

template <class T> void BondStore::resize_table(Table<T> &t, int n, int w, int nkeep, bool widen)
{
  if (!t.on) return;
  if (t.entry) {
    const bool kept = !widen || (t.flags & WIDENS);
    t.resize(n, w, kept ? nkeep : 0, kept ? w : 0);
  } else {
    const int nc = t.ncomp;
    t.resize(n, nc, nkeep, nc);
    for (int i = nkeep; i < n; i++)
      for (int c = 0; c < nc; c++) t.rowp[i][c] = t.clear;
  }
}

void BondStore::resize_rows(int n)
{
  if (n == nrows) return;
  const int nkeep = std::min(n, nrows);
  for (auto &t : ints) resize_table(t, n, nwidth, nkeep, false);
  for (auto &t : doubles) resize_table(t, n, nwidth, nkeep, false);
  nrows = n;
}

void BondStore::rewidth(int w, int n, int nkeep)
{
  w = std::max(w, 1);
  nkeep = std::min({nkeep, nrows, n});
  for (auto &t : ints) resize_table(t, n, w, nkeep, true);
  for (auto &t : doubles) resize_table(t, n, w, nkeep, true);
  nwidth = w;
  nrows = n;
}

void BondStore::copy_row(int from, int to, int nentries)
{
  for (auto &t : ints) {
    if (!t.on) continue;
    const int nc = t.entry ? nentries : t.ncomp;
    for (int c = 0; c < nc; c++) t.rowp[to][c] = t.rowp[from][c];
  }
  for (auto &t : doubles) {
    if (!t.on) continue;
    const int nc = t.entry ? nentries : t.ncomp;
    for (int c = 0; c < nc; c++) t.rowp[to][c] = t.rowp[from][c];
  }
}

void BondStore::clear_row(int i)
{
  for (auto &t : ints)
    if (!t.entry && t.on) t.rowp[i][0] = t.clear;
  for (auto &t : doubles)
    if (!t.entry && t.on)
      for (int c = 0; c < t.ncomp; c++) t.rowp[i][c] = t.clear;
}

int BondStore::row_record_size(int flag) const
{
  int n = 0;
  for (const Field &f : order)
    if (f.is_int ? (ints[f.h].flags & flag) : (doubles[f.h].on && (doubles[f.h].flags & flag)))
      n += f.is_int ? 1 : doubles[f.h].ncomp;
  return n;
}

int BondStore::pack_row_fields(int i, int flag, double *buf) const
{
  int m = 0;
  for (const Field &f : order) {
    if (f.is_int) {
      if (ints[f.h].flags & flag) buf[m++] = static_cast<double>(ints[f.h].rowp[i][0]);
    } else if (doubles[f.h].on && (doubles[f.h].flags & flag)) {
      for (int c = 0; c < doubles[f.h].ncomp; c++) buf[m++] = doubles[f.h].rowp[i][c];
    }
  }
  return m;
}

int BondStore::unpack_row_fields(int i, int flag, const double *buf)
{
  int m = 0;
  for (const Field &f : order) {
    if (f.is_int) {
      if (ints[f.h].flags & flag) ints[f.h].rowp[i][0] = static_cast<int>(buf[m++]);
    } else if (doubles[f.h].on && (doubles[f.h].flags & flag)) {
      for (int c = 0; c < doubles[f.h].ncomp; c++) doubles[f.h].rowp[i][c] = buf[m++];
    }
  }
  return m;
}

std::vector<std::string> BondStore::row_record_names(int flag) const
{
  std::vector<std::string> names;
  for (const Field &f : order) {
    const int fl = f.is_int ? ints[f.h].flags : (doubles[f.h].on ? doubles[f.h].flags : 0);
    if (fl & flag) names.push_back(f.is_int ? ints[f.h].name : doubles[f.h].name);
  }
  return names;
}

int BondStore::entry_record_size(int flag) const
{
  int n = 0;
  for (const auto &t : doubles)
    if (t.entry && t.on && (t.flags & flag)) n++;
  return n;
}

int BondStore::pack_entry_fields(int i, int flag, int n, double *buf) const
{
  int m = 0;
  for (const auto &t : doubles)
    if (t.entry && t.on && (t.flags & flag))
      for (int k = 0; k < n; k++) buf[m++] = t.rowp[i][k];
  return m;
}

int BondStore::unpack_entry_fields(int i, int flag, int n, const double *buf)
{
  int m = 0;
  for (auto &t : doubles)
    if (t.entry && t.on && (t.flags & flag))
      for (int k = 0; k < n; k++) t.rowp[i][k] = buf[m++];
  return m;
}

std::vector<std::string> BondStore::entry_record_names(int flag) const
{
  std::vector<std::string> names;
  for (const auto &t : doubles)
    if (t.entry && t.on && (t.flags & flag)) names.push_back(t.name + "[entry]");
  return names;
}

double BondStore::memory_usage() const
{
  double bytes = 0.0;
  for (const auto &t : ints) bytes += t.capacity + t.rowp.capacity() * sizeof(int *);
  for (const auto &t : doubles) bytes += t.capacity + t.rowp.capacity() * sizeof(double *);
  return bytes;
}

}    // namespace PeriShale
