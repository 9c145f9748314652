/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The two numbers of every bond entry the kernel reads besides its
   partner: the reference length xi and the stiffness K = c(xi) A_j / xi.
   Two layouts hold them, with the same bits:

   - SHARED (the default): per entry one int, the index of its (xi, K)
     pair in this rank's table of distinct pairs. On a lattice a rank has
     a few hundred distinct pairs among hundreds of millions of entries
     (the lengths of one family, times the materials), so an entry costs 4
     bytes instead of 16: 8 bytes with its partner instead of 20.
   - FULL: two doubles per entry, for bodies whose pairs are nearly all
     distinct (off-lattice particles, Weibull heterogeneity, the softening
     law, whose K changes bond by bond in the kernel) and the state-based
     model. SHARED turns into FULL by itself where its table would pass
     an eighth of the entries (then the index costs more than it saves).

   Readers take xi(i, k) and k(i, k), or a row into a buffer (row()); the
   writers are the family build (set_xi), the rows arriving from another
   rank or a restart file (set_xi) and the refresh of the stiffnesses at
   re-neighboring (begin_refresh ... end_refresh), which builds the table
   anew, so that pairs no entry uses any more do not accumulate. No LAMMPS
   header: unit tested on its own.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_ENTRY_CONSTANTS_H
#define LMP_PERI_SHALE_ENTRY_CONSTANTS_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace PeriShale {

class BondStore;

class EntryConstants {
 public:
  enum Layout { FULL, SHARED };
  // the store's entry fields that hold the numbers: the lengths (double,
  // WIDENS | OPTIONAL), the stiffnesses (double, OPTIONAL) and the index
  // (int, WIDENS | OPTIONAL); the store allocates one layout's
  EntryConstants(BondStore &store, int xi_field, int k_field, int index_field);

  Layout layout() const { return idx ? SHARED : FULL; }
  // the row pointers again (after every change of the store's shape)
  void sync();
  // start again (the rows hold no numbers yet: a new family build)
  void reset(Layout want);
  // the layout `want` for rows [0, nrows) with n[i] entries each, their
  // numbers kept; SHARED stays FULL where the pairs would pass the limit.
  // Returns the layout it has.
  Layout arrange(Layout want, int nrows, const int *n);

  double xi(int i, int k) const { return idx ? tab[2 * idx[i][k]] : r0[i][k]; }
  double k(int i, int k) const { return idx ? tab[2 * idx[i][k] + 1] : kb[i][k]; }
  // row i's first n numbers: *xi and *k point at the rows themselves
  // (FULL) or at xbuf and kbuf, filled (SHARED)
  void row(int i, int n, double *xbuf, double *kbuf, const double **xi, const double **k) const
  {
    if (!idx) {
      *xi = r0[i];
      *k = kb[i];
      return;
    }
    const int *c = idx[i];
    const double *t = tab.data();
    for (int m = 0; m < n; m++) {
      xbuf[m] = t[2 * c[m]];
      kbuf[m] = t[2 * c[m] + 1];
    }
    *xi = xbuf;
    *k = kbuf;
  }
  // the rows themselves (nullptr when SHARED)
  double *const *full_xi() const { return r0; }
  double *const *full_k() const { return kb; }
  // SHARED: row i's indices and the pairs, xi then K (nullptr when FULL)
  const int *index_row(int i) const { return idx ? idx[i] : nullptr; }
  const double *pairs() const { return idx ? tab.data() : nullptr; }

  // entry k of row i gets the length xi (its K stays, until the next
  // refresh sets it); not during a refresh
  void set_xi(int i, int k, double xi);

  // the refresh: every row of [0, nrows) in increasing order, its n
  // lengths (refresh_lengths: valid until the next call) and then its n
  // new stiffnesses (refresh_row; its lengths stay); a SHARED table is
  // built anew (xi(), k() and row() are not for rows during a refresh)
  void begin_refresh();
  const double *refresh_lengths(int i, int n);
  // (the same lengths into out, for any row not refreshed yet: reads only,
  // so several threads may call it at once)
  void refresh_lengths_into(int i, int n, double *out) const;
  void refresh_row(int i, int n, const double *k);
  void end_refresh();

  // SHARED found too many distinct pairs since the last reset() (it stays
  // FULL until then)
  bool overflowed_since_reset() const { return overflowed; }
  // distinct pairs of the table (0 when FULL), and the most it may hold
  std::size_t distinct() const { return idx ? tab.size() / 2 : 0; }
  std::size_t limit() const;
  // bytes of the table (the rows are the store's)
  double memory_usage() const;

 private:
  BondStore &store;
  int fxi, fk, fidx;
  double **r0 = nullptr, **kb = nullptr;
  int **idx = nullptr;
  // SHARED: the pairs (xi, K), two doubles each, and an open-addressing
  // hash of them (slot: index + 1, 0 empty)
  std::vector<double> tab;
  std::vector<std::uint32_t> slots;
  // a refresh: the table it replaces (rows below `done` index the new
  // one), and per old index the new index it became last (-1: none yet)
  bool overflowed = false;
  bool refreshing = false;
  int done = 0;
  std::vector<double> old;
  std::vector<int> memo;
  std::vector<double> xrow;    // a row's lengths during its refresh
  // the last pair set_xi found for each entry number (on a lattice entry
  // k of most rows has the same length: the family's shape)
  struct Last {
    std::uint64_t x = 0, k = 0;
    int at = -1;
  };
  std::vector<Last> last;

  void clear_table();
  // index of the pair (xi, k) in tab, inserted if new; -1 when the table
  // is full (limit())
  int find_or_insert(double xi, double k);
  void rehash(std::size_t nslots);
  // every row of the store to FULL (rows below `done` of a refresh from
  // the new table, the others from the old one)
  void to_full();
};

}    // namespace PeriShale

#endif
