/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The per-bond storage of the bond fix, as a registry (after the generic
   per-bond storage of LAMMPS's BPM package): rows of per-entry fields, one
   row per particle and one entry per bond of its family, and per-particle
   fields beside them. A field is one declaration (its name, its type and
   whether it travels with its particle and is written to restart files);
   growing, widening, copying, clearing and packing the rows then cover it
   with no further code. Every table is one contiguous block of rows, 64
   bytes aligned, addressed through row pointers (T **), as LAMMPS's
   Memory::create lays out its 2d arrays, so the force loops read it as
   they always did. No LAMMPS header: unit tested on its own.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_STORE_H
#define LMP_PERI_SHALE_BOND_STORE_H

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace PeriShale {

class BondStore {
 public:
  // what a field does besides living in the rows
  enum {
    TRAVELS = 1,    // packed with its particle when it moves to another rank
    RESTART = 2,    // written to restart files with its particle
    WIDENS = 4,     // (entry fields) kept when the rows grow wider (else undefined)
    OPTIONAL = 8    // no storage until enable(): a body without the physics
                    // (or the layout) that needs it pays nothing
  };
  // declarations (before the first rows): each returns the field's handle.
  // Entry fields have one value per entry of a row; row fields ncomp values
  // per row; `clear` is a new or cleared row's value.
  int add_entry_int(const std::string &name, int flags);
  int add_entry_double(const std::string &name, int flags);
  int add_row_int(const std::string &name, int flags, int clear);
  int add_row_double(const std::string &name, int flags, double clear, int ncomp = 1);

  // an OPTIONAL double field gets its storage (every entry 0, every row
  // its clear value), and from then on is in the records of its flags;
  // enabled() says whether it has it
  void enable(int h);
  bool enabled(int h) const { return doubles[h].on; }
  // the same for an OPTIONAL int field
  void enable_int(int h);
  bool enabled_int(int h) const { return ints[h].on; }
  // an OPTIONAL field's storage given back (its values are lost; enabled()
  // is false until enable() again)
  void disable(int h);
  void disable_int(int h);

  int rows() const { return nrows; }
  int width() const { return nwidth; }
  // rows [0, n): the first min(n, rows()) keep what they hold, new ones are
  // cleared
  void resize_rows(int n);
  // entries per row w, with rows [0, n): rows [0, nkeep) keep their first
  // min(w, width()) entries of the WIDENS fields and every row field, the
  // others are cleared
  void rewidth(int w, int n, int nkeep);
  // row `to` becomes a copy of row `from` (its first nentries entries)
  void copy_row(int from, int to, int nentries);
  // a row's row fields to their clear values (its entries are left as
  // they are: the row's entry count, a row field, says none is valid)
  void clear_row(int i);

  // (valid until the rows change shape; nullptr for an OPTIONAL field not
  // enabled)
  int **entry_int(int h) { return ints[h].on ? ints[h].rowp.data() : nullptr; }
  double **entry_double(int h) { return doubles[h].on ? doubles[h].rowp.data() : nullptr; }
  int *row_int(int h) { return ints[h].data.get(); }
  // (ncomp > 1: the row pointers, as entry_double; nullptr for an OPTIONAL
  // field not enabled)
  double *row_double(int h) { return doubles[h].on ? doubles[h].data.get() : nullptr; }
  double **row_double_rows(int h) { return doubles[h].on ? doubles[h].rowp.data() : nullptr; }

  // the row fields with flag (TRAVELS or RESTART), in declaration order:
  // doubles per row, and packing them (returns the doubles written/read)
  int row_record_size(int flag) const;
  int pack_row_fields(int i, int flag, double *buf) const;
  int unpack_row_fields(int i, int flag, const double *buf);
  // the names of the row fields with flag, in order (for a restart record)
  std::vector<std::string> row_record_names(int flag) const;
  // the entry fields (double) with flag: doubles per entry, packing the
  // first n entries of row i (entry by entry, fields in declaration
  // order), and their names (each with "[entry]")
  int entry_record_size(int flag) const;
  int pack_entry_fields(int i, int flag, int n, double *buf) const;
  int unpack_entry_fields(int i, int flag, int n, const double *buf);
  std::vector<std::string> entry_record_names(int flag) const;

  // bytes held
  double memory_usage() const;

 private:
  struct Free {
    void operator()(void *p) const;
  };
  template <class T> struct Table {
    std::string name;
    int flags = 0;
    bool entry = true;    // entry field (width columns) or row field
    int ncomp = 1;
    bool on = true;    // has storage (false: an OPTIONAL field not enabled)
    T clear{};
    std::unique_ptr<T, Free> data;
    std::vector<T *> rowp;
    std::size_t capacity = 0;
    void resize(int rows, int cols, int keep_rows, int keep_cols);
  };
  std::vector<Table<int>> ints;
  std::vector<Table<double>> doubles;
  int nrows = 0, nwidth = 1;
  template <class T> void resize_table(Table<T> &t, int n, int w, int nkeep, bool widen);
  template <class T> void enable_table(Table<T> &t);
  template <class T> void disable_table(Table<T> &t);
  template <class T>
  int add_entry(std::vector<Table<T>> &tables, const std::string &name, int flags);
  struct Field {
    bool is_int;
    int h;
  };
  std::vector<Field> order;    // row fields in declaration order
};

}    // namespace PeriShale

#endif
