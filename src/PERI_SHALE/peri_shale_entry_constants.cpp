/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Each bond entry's length and stiffness, shared or per entry (see
   peri_shale_entry_constants.h).
------------------------------------------------------------------------- */

#include "peri_shale_entry_constants.h"

#include "peri_shale_bond_store.h"
#include "peri_shale_numerics.h"

#include <algorithm>
#include <cstring>

namespace PeriShale {

namespace {
  std::uint64_t bits(double v)
  {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  // (a pair's slot: its two words mixed)
  std::uint64_t mix(std::uint64_t a, std::uint64_t b)
  {
    return splitmix64(a ^ splitmix64(b));
  }
}    // namespace

EntryConstants::EntryConstants(BondStore &store, int xi_field, int k_field, int index_field) :
    store(store), fxi(xi_field), fk(k_field), fidx(index_field)
{
  sync();
}

void EntryConstants::sync()
{
  r0 = store.entry_double(fxi);
  kb = store.entry_double(fk);
  idx = store.entry_int(fidx);
}

std::size_t EntryConstants::limit() const
{
  const std::size_t entries = static_cast<std::size_t>(store.rows()) * store.width();
  return std::max<std::size_t>(4096, entries / 8);
}

void EntryConstants::clear_table()
{
  tab.clear();
  slots.assign(64, 0);
  last.assign(last.size(), Last());
  // (pair 0 is (0, 0): a row that never held numbers indexes a valid pair)
  find_or_insert(0.0, 0.0);
}

void EntryConstants::reset(Layout want)
{
  refreshing = false;
  overflowed = false;
  if (want == SHARED) {
    store.enable_int(fidx);
    store.disable(fxi);
    store.disable(fk);
    sync();
    clear_table();
  } else {
    store.enable(fxi);
    store.enable(fk);
    store.disable_int(fidx);
    sync();
    std::vector<double>().swap(tab);
    std::vector<std::uint32_t>().swap(slots);
  }
}

void EntryConstants::rehash(std::size_t nslots)
{
  slots.assign(nslots, 0);
  const std::size_t mask = nslots - 1;
  const std::size_t n = tab.size() / 2;
  for (std::size_t p = 0; p < n; p++) {
    std::size_t s = mix(bits(tab[2 * p]), bits(tab[2 * p + 1])) & mask;
    while (slots[s]) s = (s + 1) & mask;
    slots[s] = static_cast<std::uint32_t>(p + 1);
  }
}

int EntryConstants::find_or_insert(double xi, double k)
{
  const std::uint64_t bx = bits(xi), bk = bits(k);
  const std::size_t mask = slots.size() - 1;
  std::size_t s = mix(bx, bk) & mask;
  while (slots[s]) {
    const std::size_t p = slots[s] - 1;
    if (bits(tab[2 * p]) == bx && bits(tab[2 * p + 1]) == bk) return static_cast<int>(p);
    s = (s + 1) & mask;
  }
  const std::size_t p = tab.size() / 2;
  if (p >= limit()) return -1;
  tab.push_back(xi);
  tab.push_back(k);
  slots[s] = static_cast<std::uint32_t>(p + 1);
  if (2 * (p + 1) > slots.size()) rehash(2 * slots.size());
  return static_cast<int>(p);
}

void EntryConstants::to_full()
{
  const std::vector<double> &before = refreshing ? old : tab;
  const std::size_t nnew = tab.size() / 2, nold = before.size() / 2;
  store.enable(fxi);
  store.enable(fk);
  sync();
  const int nrows = store.rows(), w = store.width();
  for (int i = 0; i < nrows; i++) {
    const bool fresh = refreshing && i < done;
    const double *t = fresh ? tab.data() : before.data();
    const std::size_t n = fresh ? nnew : nold;
    for (int m = 0; m < w; m++) {
      const std::size_t c = static_cast<std::size_t>(idx[i][m]);
      r0[i][m] = c < n ? t[2 * c] : 0.0;
      kb[i][m] = c < n ? t[2 * c + 1] : 0.0;
    }
  }
  store.disable_int(fidx);
  sync();
  std::vector<double>().swap(tab);
  std::vector<double>().swap(old);
  std::vector<std::uint32_t>().swap(slots);
  std::vector<int>().swap(memo);
}

EntryConstants::Layout EntryConstants::arrange(Layout want, int nrows, const int *n)
{
  if (refreshing || want == layout() || (want == SHARED && overflowed)) return layout();
  if (want == FULL) {
    to_full();
    return FULL;
  }
  store.enable_int(fidx);
  sync();
  clear_table();
  for (int i = 0; i < nrows; i++)
    for (int m = 0; m < n[i]; m++) {
      const int c = find_or_insert(r0[i][m], kb[i][m]);
      if (c < 0) {
        // (too many distinct pairs: stays as it is)
        overflowed = true;
        store.disable_int(fidx);
        sync();
        std::vector<double>().swap(tab);
        std::vector<std::uint32_t>().swap(slots);
        return FULL;
      }
      idx[i][m] = c;
    }
  store.disable(fxi);
  store.disable(fk);
  sync();
  return SHARED;
}

void EntryConstants::set_xi(int i, int k, double xi)
{
  if (!idx) {
    r0[i][k] = xi;
    return;
  }
  const std::size_t n = tab.size() / 2;
  const std::size_t c = static_cast<std::size_t>(idx[i][k]);
  const double kk = c < n ? tab[2 * c + 1] : 0.0;
  const std::uint64_t bx = bits(xi), bk = bits(kk);
  if (static_cast<std::size_t>(k) >= last.size()) last.resize(k + 1);
  Last &seen = last[k];
  if (seen.at >= 0 && bx == seen.x && bk == seen.k) {
    idx[i][k] = seen.at;
    return;
  }
  const int at = find_or_insert(xi, kk);
  if (at < 0) {
    overflowed = true;
    to_full();
    r0[i][k] = xi;
    return;
  }
  idx[i][k] = at;
  seen = {bx, bk, at};
}

void EntryConstants::begin_refresh()
{
  refreshing = true;
  done = 0;
  if (!idx) return;
  old.swap(tab);
  memo.assign(old.size() / 2, -1);
  clear_table();
}

const double *EntryConstants::refresh_lengths(int i, int n)
{
  if (!idx) return r0[i];
  const std::size_t nold = old.size() / 2;
  const int *c = idx[i];
  if (xrow.size() < static_cast<std::size_t>(n)) xrow.resize(n);
  for (int m = 0; m < n; m++) {
    const std::size_t o = static_cast<std::size_t>(c[m]);
    xrow[m] = o < nold ? old[2 * o] : 0.0;
  }
  return xrow.data();
}

void EntryConstants::refresh_lengths_into(int i, int n, double *out) const
{
  if (!idx) {
    for (int m = 0; m < n; m++) out[m] = r0[i][m];
    return;
  }
  const std::size_t nold = old.size() / 2;
  const int *c = idx[i];
  for (int m = 0; m < n; m++) {
    const std::size_t o = static_cast<std::size_t>(c[m]);
    out[m] = o < nold ? old[2 * o] : 0.0;
  }
}

void EntryConstants::refresh_row(int i, int n, const double *k)
{
  if (idx) {
    const std::size_t nold = old.size() / 2;
    int *c = idx[i];
    // (xrow: the row's lengths, from refresh_lengths)
    for (int m = 0; m < n; m++) {
      const std::size_t o = static_cast<std::size_t>(c[m]);
      // (the old pair's new index, when its new stiffness is the same)
      if (o < nold && memo[o] >= 0 && bits(tab[2 * memo[o] + 1]) == bits(k[m])) {
        c[m] = memo[o];
        continue;
      }
      const int at = find_or_insert(xrow[m], k[m]);
      if (at < 0) {
        // (too many distinct pairs: every row per entry from here on; this
        // row's numbers are those it was given)
        done = i;
        overflowed = true;
        to_full();
        for (int q = 0; q < n; q++) {
          r0[i][q] = xrow[q];
          kb[i][q] = k[q];
        }
        done = i + 1;
        return;
      }
      if (o < nold) memo[o] = at;
      c[m] = at;
    }
    done = i + 1;
    return;
  }
  for (int m = 0; m < n; m++) kb[i][m] = k[m];
  done = i + 1;
}

void EntryConstants::end_refresh()
{
  refreshing = false;
  std::vector<double>().swap(old);
  std::vector<int>().swap(memo);
}

double EntryConstants::memory_usage() const
{
  return static_cast<double>(tab.capacity() * sizeof(double) +
                             slots.capacity() * sizeof(std::uint32_t) +
                             old.capacity() * sizeof(double) + memo.capacity() * sizeof(int));
}

}    // namespace PeriShale
