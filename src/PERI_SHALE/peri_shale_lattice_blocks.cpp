/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_lattice_blocks.h"

#include "peri_shale_entry_constants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace PeriShale {

void LatticeBlocks::clear()
{
  blocks.clear();
  cell_atom.clear();
  in_block.clear();
  copy.clear();
  for (auto &g : grid) g.clear();
  rows_in_blocks = entries_in_blocks = 0;
  offsets.clear();
  col.clear();
  cols.clear();
  smin.clear();
  over_budget = false;
  offsets_by_cell = false;
  live.clear();
  cell_nbroken.clear();
}

namespace {
  // relative tolerance of "on the lattice" (positions and vectors made by
  // LAMMPS's lattice commands carry round-off of 1e-16 of the box)
  constexpr double ON_LATTICE = 1.0e-6;
  constexpr int PAD = BLOCK_CELLS;    // grid cells beyond each x line's ends
  typedef std::array<long, 3> Cell;
}    // namespace

namespace {
  // The build in its steps (each a member function): the lattice spacings,
  // every candidate row's cell and offsets, the grid, the rows' patterns in
  // grid order, the runs of one pattern cut into blocks, and the blocks'
  // arrays.
  class LatticeBuild {
   public:
    LatticeBuild(const LatticeRowsView &view, LatticeBlocks &result) :
        v(view), out(result), nlocal(view.nlocal), nall(view.nall)
    {
    }
    void run()
    {
      out.clear();
      out.in_block.assign(v.nlocal, 0);
      if (!spacings()) return;
      cells();
      if (!grid()) return;
      patterns_in_grid_order();
      if (!runs()) return;
      fill();
    }

   private:
    const LatticeRowsView &v;
    LatticeBlocks &out;
    const int nlocal, nall;
    std::vector<char> cand;
    double a[3] = {0.0, 0.0, 0.0}, inv_a[3] = {0.0, 0.0, 0.0};
    int first = -1;
    long wrap_cells[3] = {0, 0, 0};    // cells per box length (periodic axes; 0: not whole)
    long ref_cells[3] = {0, 0, 0};     // ... per reference box length
    std::vector<Cell> own;             // each atom's cell from its reference position
    std::vector<char> on_lattice;      // ... and whether that is a lattice point
    std::vector<Cell> cell;
    std::vector<char> has, bad;
    Cell rlo{0, 0, 0}, rhi{0, 0, 0};    // cells read for broken entries (not claimed)
    bool rany = false;
    std::vector<long> ofirst;    // each candidate's offsets, flat: row i's from ofirst[i]
    int ax[3] = {0, 1, 2};
    Cell lo{0, 0, 0};
    long nx = 0, ny = 0, nz = 0, ngrid = 0;
    std::vector<std::vector<long>> patterns;
    std::vector<std::pair<long, int>> order;    // (grid index, row)
    std::vector<int> pattern_of;
    struct Pending {
      long c0;
      int pattern;
      int atoms[BLOCK_CELLS];
    };
    std::vector<Pending> pending;

    // the atom an entry's offset is taken from: the partner, also for a
    // broken entry while its partner is still on this rank (or -1)
    int partner(int i, int k) const
    {
      const int j = v.link[i][k];
      if (j >= 0) return j < nall ? j : -1;
      const int p = v.broken_partner ? v.broken_partner(j) : -1;
      return (p >= 0 && p < nall) ? p : -1;
    }
    bool candidate(int i) const
    {
      if (v.npartner[i] <= 0 || (v.skip && v.skip[i])) return false;
      for (int k = 0; k < v.npartner[i]; k++)
        if (partner(i, k) < 0) return false;
      return true;
    }
    // (the geometry only makes the layout regular: whatever cells the
    // rounding gives, a row's partners are read from the cells their atoms
    // were copied to, one atom per cell; so a fast rounding will do)
    static long nearest(double q) { return static_cast<long>(q + (q < 0.0 ? -0.5 : 0.5)); }
    void vec(int i, int j, double *d) const
    {
      for (int c = 0; c < 3; c++) {
        d[c] = v.x0[3 * j + c] - v.x0[3 * i + c];
        if (v.periodic[c] && v.prd[c] > 0.0)
          d[c] -= v.prd[c] * static_cast<double>(nearest(d[c] / v.prd[c]));
      }
    }
    bool to_int(double d, int c, long &n) const
    {
      if (a[c] == 0.0) {
        n = 0;
        return std::fabs(d) <= ON_LATTICE * (a[0] + a[1] + a[2]);
      }
      const double q = d * inv_a[c];
      n = nearest(q);
      return std::fabs(q - static_cast<double>(n)) <= ON_LATTICE * (1.0 + std::fabs(q));
    }
    void reach_cell(const Cell &c)
    {
      for (int a3 = 0; a3 < 3; a3++) {
        rlo[a3] = rany ? std::min(rlo[a3], c[a3]) : c[a3];
        rhi[a3] = rany ? std::max(rhi[a3], c[a3]) : c[a3];
      }
      rany = true;
    }
    // (offsets packed: 10 bits per axis)
    static std::uint32_t pack(const Cell &o)
    {
      return static_cast<std::uint32_t>((o[0] + 512) | ((o[1] + 512) << 10) | ((o[2] + 512) << 20));
    }
    static long unpack(std::uint32_t p, int c)
    {
      return static_cast<long>((p >> (10 * c)) & 1023u) - 512;
    }
    long linear(const Cell &c) const
    {
      return (c[ax[0]] - lo[ax[0]] + PAD) +
          nx * ((c[ax[1]] - lo[ax[1]]) + ny * (c[ax[2]] - lo[ax[2]]));
    }
    // an atom's cell (each atom one cell, or bad)
    void claim(int j, const Cell &cj)
    {
      if (!has[j]) {
        cell[j] = cj;
        has[j] = 1;
      } else if (cell[j][0] != cj[0] || cell[j][1] != cj[1] || cell[j][2] != cj[2])
        bad[j] = 1;
    }
    bool spacings();
    void cells();
    bool grid();
    void patterns_in_grid_order();
    bool runs();
    void fill();
    static constexpr std::uint32_t EMPTY_SLOT = 0xffffffffu;
    unsigned column_index(const double *column, std::vector<std::uint32_t> &slots);
    static std::uint64_t column_hash(const std::uint64_t *w);
  };

  /* ----------------------------------------------------------------------
   the spacings: per axis the median over (up to 1000) rows of each row's
   smallest nonzero reference-vector component (a particle off the lattice
   does not set the grid for the others); false: no candidate
------------------------------------------------------------------------- */

  bool LatticeBuild::spacings()
  {
    cand.assign(nlocal, 0);
    std::vector<double> amin[3];
    const int every = 1 + nlocal / 1000;
    for (int i = 0; i < nlocal; i++) {
      if (!(cand[i] = candidate(i))) continue;
      if (first < 0) first = i;
      if (i % every) continue;
      double m[3] = {0.0, 0.0, 0.0};
      for (int k = 0; k < v.npartner[i]; k++) {
        double d[3];
        vec(i, partner(i, k), d);
        for (int c = 0; c < 3; c++) {
          const double ad = std::fabs(d[c]);
          if (ad > ON_LATTICE * v.constants->xi(i, k) && (m[c] == 0.0 || ad < m[c])) m[c] = ad;
        }
      }
      for (int c = 0; c < 3; c++)
        if (m[c] > 0.0) amin[c].push_back(m[c]);
    }
    for (int c = 0; c < 3; c++) {
      if (amin[c].empty()) continue;
      auto mid = amin[c].begin() + amin[c].size() / 2;
      std::nth_element(amin[c].begin(), mid, amin[c].end());
      a[c] = *mid;
    }
    return first >= 0;
  }

  /* ----------------------------------------------------------------------
   every candidate's cell and its entries' offsets (integers of the
   spacings); a row with an offset beyond +-511 cells stays with the rows
------------------------------------------------------------------------- */

  void LatticeBuild::cells()
  {
    for (int c = 0; c < 3; c++) inv_a[c] = a[c] > 0.0 ? 1.0 / a[c] : 0.0;
    const double *o = v.x0 + 3 * first;
    for (int c = 0; c < 3; c++) {
      if (!v.periodic[c] || !(a[c] > 0.0) || !(v.box[c] > 0.0)) continue;
      const double q = v.box[c] / a[c];
      if (std::fabs(q - static_cast<double>(nearest(q))) <= ON_LATTICE * q)
        wrap_cells[c] = nearest(q);
    }
    cell.assign(nall, Cell{0, 0, 0});
    has.assign(nall, 0);
    bad.assign(nall, 0);
    // Each atom's own cell from its reference position, when every periodic
    // axis's reference box is a whole number of cells (the minimum image is
    // then an integer one): an entry's offset is the difference of two
    // cells. (Otherwise each entry's reference vector is rounded, as the
    // minimum image of the reference box gives it.) Either way the claims
    // below check that the layout is one atom per cell.
    // (an axis without a spacing, z in 2d, holds every atom in one plane:
    // its offsets are 0 whatever its periodicity)
    bool by_atom = true;
    for (int c = 0; c < 3; c++) {
      ref_cells[c] = 0;
      if (!v.periodic[c] || !(v.prd[c] > 0.0) || !(a[c] > 0.0)) continue;
      const double q = v.prd[c] / a[c];
      if (std::fabs(q - static_cast<double>(nearest(q))) <= ON_LATTICE * q)
        ref_cells[c] = nearest(q);
      else
        by_atom = false;
    }
    out.offsets_by_cell = by_atom;
    if (by_atom) {
      own.resize(nall);
      on_lattice.assign(nall, 0);
      for (int j = 0; j < nall; j++) {
        bool ok = true;
        for (int c = 0; c < 3 && ok; c++) ok = to_int(v.x0[3 * j + c] - o[c], c, own[j][c]);
        on_lattice[j] = ok;
      }
    }
    ofirst.assign(nlocal + 1, 0);
    for (int i = 0; i < nlocal; i++) ofirst[i + 1] = ofirst[i] + (cand[i] ? v.npartner[i] : 0);
    // (kept in `out` between builds: fresh pages of this size cost more than
    // the build)
    std::vector<std::uint32_t> &offs = out.scratch_offsets;
    offs.resize(ofirst[nlocal]);
    for (int i = 0; i < nlocal; i++) {
      if (!cand[i]) continue;
      Cell ci;
      bool ok = true;
      for (int c = 0; c < 3 && ok; c++) ok = to_int(v.x0[3 * i + c] - o[c], c, ci[c]);
      // (a particle LAMMPS wrapped through a periodic boundary since its
      // reference position: its cell moves with it by the box's cells, so it
      // and the partners its rows reach through the boundary stay neighbours)
      for (int c = 0; c < 3 && ok; c++)
        if (v.x && v.periodic[c] && wrap_cells[c] > 0)
          ci[c] -= wrap_cells[c] * nearest((v.x0[3 * i + c] - v.x[3 * i + c]) / v.box[c]);
      std::uint32_t *oi = offs.data() + ofirst[i];
      if (by_atom) {
        // (the offsets from the atoms' own cells: integers only)
        ok = on_lattice[i];
        for (int k = 0; k < v.npartner[i] && ok; k++) {
          const int j = partner(i, k);
          ok = on_lattice[j];
          Cell ok3;
          for (int c = 0; c < 3 && ok; c++) {
            long d = own[j][c] - own[i][c];
            const long w = ref_cells[c];
            if (w > 0 && (2 * d >= w || 2 * d <= -w))
              d -= w * nearest(static_cast<double>(d) / static_cast<double>(w));
            ok3[c] = d;
            ok = d > -512 && d < 512;
          }
          if (ok) oi[k] = pack(ok3);
        }
      } else {
        for (int k = 0; k < v.npartner[i] && ok; k++) {
          double d[3];
          Cell ok3;
          vec(i, partner(i, k), d);
          for (int c = 0; c < 3 && ok; c++) ok = to_int(d[c], c, ok3[c]) && std::labs(ok3[c]) < 512;
          if (ok) oi[k] = pack(ok3);
        }
      }
      if (!ok) {
        cand[i] = 0;
        continue;
      }
      // the row's own cell, then its partners'
      claim(i, ci);
      for (int k = 0; k < v.npartner[i]; k++) {
        Cell cj;
        for (int c = 0; c < 3; c++) cj[c] = ci[c] + unpack(oi[k], c);
        // (a broken entry's cell is read, but its value is not used: no claim)
        if (v.link[i][k] >= 0)
          claim(v.link[i][k], cj);
        else
          reach_cell(cj);
      }
    }
  }

  /* ----------------------------------------------------------------------
   the grid: the cells' bounding box, each line along the fast axis padded
   at both ends; axes in the order (fast, next, last); false: too sparse
------------------------------------------------------------------------- */

  bool LatticeBuild::grid()
  {
    ax[0] = v.fast_axis;
    ax[1] = v.fast_axis == 0 ? 1 : 0;
    ax[2] = 2;
    Cell hi{0, 0, 0};
    bool any = false;
    for (int j = 0; j < nall; j++) {
      if (!has[j]) continue;
      for (int c = 0; c < 3; c++) {
        lo[c] = any ? std::min(lo[c], cell[j][c]) : cell[j][c];
        hi[c] = any ? std::max(hi[c], cell[j][c]) : cell[j][c];
      }
      any = true;
    }
    if (rany)
      for (int c = 0; c < 3; c++) {
        lo[c] = std::min(lo[c], rlo[c]);
        hi[c] = std::max(hi[c], rhi[c]);
      }
    nx = hi[ax[0]] - lo[ax[0]] + 1 + 2 * PAD;
    ny = hi[ax[1]] - lo[ax[1]] + 1;
    nz = hi[ax[2]] - lo[ax[2]] + 1;
    // (particles far apart on a sparse lattice: no blocks rather than a huge grid)
    const double ncells = static_cast<double>(nx) * ny * nz;
    if (ncells > 16.0 * nall + 1.0e6) return false;
    ngrid = nx * ny * nz + nx + 2 * PAD;
    std::vector<int> occupant(ngrid, -1);
    for (int j = 0; j < nall; j++) {
      if (!has[j]) continue;
      int &w = occupant[linear(cell[j])];
      if (w < 0)
        w = j;
      else
        bad[j] = bad[w] = 1;
    }
    return true;
  }

  /* ----------------------------------------------------------------------
   eligible rows, their patterns, in grid order (a pattern is found by a
   hash of its offsets, checked entry by entry; most rows have the pattern
   of the row before)
------------------------------------------------------------------------- */

  void LatticeBuild::patterns_in_grid_order()
  {
    std::unordered_multimap<std::uint64_t, int> pattern_by_hash;
    pattern_of.assign(nlocal, -1);
    const std::vector<std::uint32_t> &offs = out.scratch_offsets;
    std::vector<long> key;
    int last = -1;
    for (int i = 0; i < nlocal; i++) {
      if (!cand[i] || bad[i]) continue;
      bool ok = true;
      for (int k = 0; k < v.npartner[i] && ok; k++) ok = v.link[i][k] < 0 || !bad[v.link[i][k]];
      if (!ok) continue;
      const std::uint32_t *oi = offs.data() + ofirst[i];
      key.resize(v.npartner[i]);
      std::uint64_t h = 1469598103934665603ULL;
      for (int k = 0; k < v.npartner[i]; k++) {
        key[k] = unpack(oi[k], ax[0]) + nx * (unpack(oi[k], ax[1]) + ny * unpack(oi[k], ax[2]));
        h = (h ^ static_cast<std::uint64_t>(key[k])) * 1099511628211ULL;
      }
      int id = -1;
      if (last >= 0 && patterns[last] == key) {
        id = last;
      } else {
        auto range = pattern_by_hash.equal_range(h);
        for (auto it = range.first; it != range.second && id < 0; ++it)
          if (patterns[it->second] == key) id = it->second;
        if (id < 0) {
          id = static_cast<int>(patterns.size());
          patterns.push_back(key);
          pattern_by_hash.emplace(h, id);
        }
      }
      last = id;
      pattern_of[i] = id;
      order.emplace_back(linear(cell[i]), i);
    }
    std::sort(order.begin(), order.end());
  }

  /* ----------------------------------------------------------------------
   runs of consecutive cells with one pattern, cut into blocks of 8 (a run
   of n cells: ceil(n / 8) blocks of as equal sizes as can be, so no run of
   4 or more leaves a short tail to the rows); false: none
------------------------------------------------------------------------- */

  bool LatticeBuild::runs()
  {
    std::size_t p = 0;
    while (p < order.size()) {
      std::size_t q = p + 1;
      const int pat = pattern_of[order[p].second];
      while (q < order.size() && order[q].first == order[q - 1].first + 1 &&
             pattern_of[order[q].second] == pat)
        q++;
      const std::size_t n = q - p;
      if (n >= static_cast<std::size_t>(BLOCK_MIN_CELLS)) {
        const std::size_t nb = (n + BLOCK_CELLS - 1) / BLOCK_CELLS;
        std::size_t s0 = p;
        for (std::size_t b = 0; b < nb; b++) {
          const std::size_t len = n / nb + (b < n % nb ? 1 : 0);
          Pending blk{order[s0].first, pat, {}};
          for (std::size_t l = 0; l < static_cast<std::size_t>(BLOCK_CELLS); l++)
            blk.atoms[l] = (l < len) ? order[s0 + l].second : -1;
          pending.push_back(blk);
          s0 += len;
        }
      }
      p = q;
    }
    return !pending.empty();
  }

  /* ----------------------------------------------------------------------
   the blocks' arrays: the patterns' offsets, per block its entries' xi and
   K lane by lane (the live mask where a row has broken entries), its cells'
   atoms and smallest breaking stretches; the atoms to copy into the grid
------------------------------------------------------------------------- */

  void LatticeBuild::fill()
  {
    std::vector<long> pattern_start(patterns.size(), -1);
    std::vector<int> pattern_npad(patterns.size(), 0);
    for (std::size_t t = 0; t < patterns.size(); t++) {
      const int n = static_cast<int>(patterns[t].size());
      const int npad = (n + 7) / 8 * 8;
      pattern_npad[t] = npad;
      pattern_start[t] = static_cast<long>(out.offsets.size());
      out.offsets.insert(out.offsets.end(), patterns[t].begin(), patterns[t].end());
      out.offsets.insert(out.offsets.end(), npad - n, 0L);
    }
    std::size_t nmask = 0, ncols = 0;
    std::vector<char> damaged(pending.size(), 0);
    for (std::size_t b = 0; b < pending.size(); b++) {
      ncols += pattern_npad[pending[b].pattern];
      for (int l = 0; l < BLOCK_CELLS; l++)
        if (pending[b].atoms[l] >= 0 && v.nbroken[pending[b].atoms[l]]) damaged[b] = 1;
      if (damaged[b]) nmask += pattern_npad[pending[b].pattern];
    }
    out.col.assign(ncols, 0u);
    out.cols.clear();
    out.live.assign(nmask, 0);
    // the distinct columns by an open-addressing hash table of column
    // numbers (4 bytes per slot, at least twice as many slots as distinct
    // columns: it grows with them, and a lattice's few stay in the caches)
    std::vector<std::uint32_t> &slots = out.scratch_slots;
    slots.assign(1024, EMPTY_SLOT);
    double column[BLOCK_COLUMN];
    out.smin.assign(pending.size() * BLOCK_CELLS, 0.0);
    out.cell_atom.assign(pending.size() * BLOCK_CELLS, -1);
    out.cell_nbroken.assign(pending.size() * BLOCK_CELLS, 0);
    std::vector<char> needed(nall, 0);
    std::size_t at = 0, atm = 0;
    for (std::size_t b = 0; b < pending.size(); b++) {
      const Pending &pb = pending[b];
      const int npad = pattern_npad[pb.pattern];
      unsigned char *live = damaged[b] ? out.live.data() + atm : nullptr;
      for (int l = 0; l < BLOCK_CELLS; l++) {
        const int i = pb.atoms[l];
        out.cell_atom[b * BLOCK_CELLS + l] = i;
        if (i < 0) continue;
        out.in_block[i] = 1;
        out.cell_nbroken[b * BLOCK_CELLS + l] = v.nbroken[i];
        out.rows_in_blocks++;
        out.entries_in_blocks += v.npartner[i];
        out.smin[b * BLOCK_CELLS + l] = v.smin[i];
        needed[i] = 1;
        for (int k = 0; k < v.npartner[i]; k++) {
          if (v.link[i][k] < 0) continue;    // broken: masked
          needed[v.link[i][k]] = 1;
          if (live) live[k] |= static_cast<unsigned char>(1u << l);
        }
      }
      // entry k's column: the cells' lengths, then their K (both 0 where a
      // cell is unused, for the padding and for a broken entry, which the
      // mask leaves out: more blocks share a column)
      for (int k = 0; k < npad; k++) {
        for (int l = 0; l < BLOCK_CELLS; l++) {
          const int i = pb.atoms[l];
          const bool on = i >= 0 && k < v.npartner[i] && v.link[i][k] >= 0;
          column[l] = on ? v.constants->xi(i, k) : 0.0;
          column[BLOCK_CELLS + l] = on ? v.constants->k(i, k) : 0.0;
        }
        out.col[at + k] = column_index(column, slots);
      }
      if (v.column_budget >= 0.0 &&
          static_cast<double>(out.cols.size()) * sizeof(double) > v.column_budget) {
        // (too many distinct columns for the memory allowed: no blocks)
        out.clear();
        out.in_block.assign(v.nlocal, 0);
        out.over_budget = true;
        return;
      }
      out.blocks.push_back({pb.c0, npad, nullptr, nullptr, nullptr, nullptr, live});
      out.blocks.back().off = out.offsets.data() + pattern_start[pb.pattern];
      out.blocks.back().col = out.col.data() + at;
      out.blocks.back().smin = out.smin.data() + b * BLOCK_CELLS;
      at += static_cast<std::size_t>(npad);
      if (live) atm += npad;
    }
    // (the table is final: now the blocks may point into it)
    for (auto &blk : out.blocks) blk.cols = out.cols.data();
    for (int j = 0; j < nall; j++)
      if (needed[j]) out.copy.emplace_back(j, linear(cell[j]));
    for (auto &g : out.grid) g.assign(ngrid, 0.0);
  }

  /* ----------------------------------------------------------------------
   the number of a column in out.cols: an equal one's (bit for bit), or
   the column appended
------------------------------------------------------------------------- */

  std::uint64_t LatticeBuild::column_hash(const std::uint64_t *w)
  {
    // (a sum of independent products, not a chain: the words mix in parallel)
    std::uint64_t h = 0;
    for (int c = 0; c < BLOCK_COLUMN; c++)
      h += (w[c] ^ (w[c] >> 29)) * (0x9e3779b97f4a7c15ULL + 2 * static_cast<std::uint64_t>(c));
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ULL;
    return h ^ (h >> 32);
  }

  unsigned LatticeBuild::column_index(const double *column, std::vector<std::uint32_t> &slots)
  {
    std::uint64_t w[BLOCK_COLUMN];
    std::memcpy(w, column, sizeof(w));
    const std::size_t mask = slots.size() - 1;
    for (std::size_t s = column_hash(w) & mask;; s = (s + 1) & mask) {
      const std::uint32_t c = slots[s];
      if (c == EMPTY_SLOT) {
        const std::uint32_t n = static_cast<std::uint32_t>(out.cols.size() / BLOCK_COLUMN);
        out.cols.insert(out.cols.end(), column, column + BLOCK_COLUMN);
        slots[s] = n;
        if (2 * (static_cast<std::size_t>(n) + 1) > slots.size()) {
          // (half full: twice the slots, every column hashed again)
          slots.assign(2 * slots.size(), EMPTY_SLOT);
          const std::size_t m2 = slots.size() - 1;
          for (std::uint32_t q = 0; q <= n; q++) {
            std::uint64_t u[BLOCK_COLUMN];
            std::memcpy(u, out.cols.data() + static_cast<std::size_t>(BLOCK_COLUMN) * q, sizeof(u));
            std::size_t t = column_hash(u) & m2;
            while (slots[t] != EMPTY_SLOT) t = (t + 1) & m2;
            slots[t] = q;
          }
        }
        return n;
      }
      // (bit for bit, word by word)
      std::uint64_t u[BLOCK_COLUMN];
      std::memcpy(u, out.cols.data() + static_cast<std::size_t>(BLOCK_COLUMN) * c, sizeof(u));
      std::uint64_t diff = 0;
      for (int q = 0; q < BLOCK_COLUMN; q++) diff |= u[q] ^ w[q];
      if (!diff) return c;
    }
  }
}    // namespace

void build_lattice_blocks(const LatticeRowsView &v, LatticeBlocks &out)
{
  LatticeBuild(v, out).run();
}

bool lattice_blocks_still_valid(const LatticeRowsView &v, const LatticeBlocks &lb)
{
  const LatticeBlocksCheck c = check_lattice_blocks(v, lb);
  return c.valid && c.cells_changed == 0;
}

LatticeBlocksCheck check_lattice_blocks(const LatticeRowsView &v, const LatticeBlocks &lb,
                                        int nthreads)
{
  LatticeBlocksCheck out;
  if (lb.blocks.empty()) return out;
  if (static_cast<int>(lb.in_block.size()) != v.nlocal) {
    out.valid = false;
    return out;
  }
  // the atom each grid cell is copied from
  long ngrid = 0;
  for (const auto &c : lb.copy) ngrid = std::max(ngrid, c.second + 1);
  for (const auto &c : lb.copy)
    if (c.first < 0 || c.first >= v.nall) {
      out.valid = false;
      return out;
    }
  std::vector<int> at(ngrid, -1);
  const long ncopy = static_cast<long>(lb.copy.size());
  (void) nthreads;
  // (each grid cell has one copy entry: any split writes the same array)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && ncopy > 4096) schedule(static)
#endif
  for (long m = 0; m < ncopy; m++) at[lb.copy[m].second] = lb.copy[m].first;
  auto same = [](double a, double b) {
    return std::memcmp(&a, &b, sizeof(double)) == 0;
  };
  // one block's cells: false when a cell that is not set apart reads
  // something a build would not give it
  auto block_ok = [&](std::size_t b, long &cells, long &entries) {
    const BondBlock &blk = lb.blocks[b];
    for (int l = 0; l < BLOCK_CELLS; l++) {
      const int i = lb.cell_atom[b * BLOCK_CELLS + l];
      if (i < 0) continue;
      const long ci = blk.c0 + l;
      if (i >= v.nlocal || ci >= ngrid || at[ci] != i) return false;
      if (v.nbroken[i] != lb.cell_nbroken[b * BLOCK_CELLS + l]) {
        // (a bond of it broke since the build: the rows compute it)
        cells++;
        entries += v.npartner[i];
        continue;
      }
      if (!same(v.smin[i], blk.smin[l])) return false;
      const int n = v.npartner[i];
      if (n > blk.npad) return false;
      for (int k = 0; k < blk.npad; k++) {
        const double *col = blk.cols + static_cast<std::size_t>(BLOCK_COLUMN) * blk.col[k];
        const int j = k < n ? v.link[i][k] : -1;
        const bool on = j >= 0;
        if (!same(col[l], on ? v.constants->xi(i, k) : 0.0) ||
            !same(col[BLOCK_CELLS + l], on ? v.constants->k(i, k) : 0.0))
          return false;
        if (blk.live && (((blk.live[k] >> l) & 1u) != 0) != on) return false;
        if (!blk.live && k < n && !on) return false;
        if (on) {
          const long cj = ci + blk.off[k];
          if (cj < 0 || cj >= ngrid || at[cj] != j) return false;
        }
      }
    }
    return true;
  };
  const long nb = static_cast<long>(lb.blocks.size());
  int bad = 0;
  long cells = 0, entries = 0;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && nb > 256) schedule(static) \
    reduction(| : bad) reduction(+ : cells, entries)
#endif
  for (long b = 0; b < nb; b++)
    if (!bad && !block_ok(static_cast<std::size_t>(b), cells, entries)) bad = 1;
  out.valid = !bad;
  out.cells_changed = cells;
  out.entries_changed = entries;
  return out;
}

}    // namespace PeriShale
