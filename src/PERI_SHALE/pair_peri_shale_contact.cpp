/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The contact candidates of pair peri/shale (see pair_peri_shale_contact.h).
------------------------------------------------------------------------- */

#include "pair_peri_shale_contact.h"

#include "atom.h"
#include "comm.h"
#include "fix_peri_shale_bonds.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_numerics.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   contact candidates, trimmed from the neighbor list each time LAMMPS
   re-neighbors: no particle moves more than half the skin before the next
   re-neighboring, so pairs now farther apart than the contact reach plus
   the skin cannot touch until then. The contact distance of each pair
   (from the reference positions) is computed here once.
------------------------------------------------------------------------- */

void PairPeriShaleContact::update(NeighList *list, const FixPeriShaleBonds *bonds,
                                  const PeriShale::BondModel &model, double contact_dx)
{
  if (neighbor->ago != 0 && ncalls == neighbor->ncalls &&
      static_cast<int>(first.size()) == list->inum + 1)
    return;
  ncalls = neighbor->ncalls;

  double **x = atom->x;
  double **x0 = atom->x0;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double dmax = 1.35 * contact_dx;
  const double reach = dmax + neighbor->skin;
  const double reachsq = reach * reach;
  const int inum = list->inum;
  const int nthreads = comm->nthreads;

  // (full list: each particle sums its own contacts, in the canonical order
  // of the reference vectors to its candidates, as the bonds do)
  struct Cand {
    double d[3];
    tagint tag;
    int j;
  };
  // the candidates of entries [from, to) into one part: its own arrays, each
  // entry's start in them (first, free_first: relative to the part)
  struct Part {
    std::vector<int> j, k, free;
    std::vector<double> d;
  };
  first.resize(inum + 1);
  free_first.resize(inum + 1);
  nbroken.resize(inum);
  const int *npartner = bonds->npartner_of();
  const int *nbroken_now = bonds->nbroken_of();
  int *const *jlocal = bonds->partner_index();
  auto entries = [&](int from, int to, Part &p) {
    std::vector<Cand> cands;
    for (int ii = from; ii < to; ii++) {
      first[ii] = static_cast<int>(p.j.size());
      free_first[ii] = static_cast<int>(p.free.size());
      const int i = list->ilist[ii];
      nbroken[ii] = nbroken_now[i];
      const int *jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      cands.clear();
      for (int jj = 0; jj < jnum; jj++) {
        const int jn = jlist[jj] & NEIGHMASK;
        if (model.peak_modulus(type[i], type[jn]) <= 0.0) continue;
        const double delx = x[i][0] - x[jn][0];
        const double dely = x[i][1] - x[jn][1];
        const double delz = x[i][2] - x[jn][2];
        if (delx * delx + dely * dely + delz * delz >= reachsq) continue;
        Cand c{{x0[jn][0] - x0[i][0], x0[jn][1] - x0[i][1], x0[jn][2] - x0[i][2]}, tag[jn], jn};
        bonds->reference_minimum_image(c.d);
        cands.push_back(c);
      }
      std::sort(cands.begin(), cands.end(), [](const Cand &a, const Cand &b) {
        if (a.d[0] != b.d[0]) return a.d[0] < b.d[0];
        if (a.d[1] != b.d[1]) return a.d[1] < b.d[1];
        if (a.d[2] != b.d[2]) return a.d[2] < b.d[2];
        return a.tag < b.tag;
      });
      for (const auto &c : cands) {
        const double r0ref = sqrt(c.d[0] * c.d[0] + c.d[1] * c.d[1] + c.d[2] * c.d[2]);
        p.j.push_back(c.j);
        p.d.push_back(MIN(0.9 * r0ref, dmax));
        int kb = -1;
        for (int kk = 0; kk < npartner[i] && kb < 0; kk++)
          if (jlocal[i][kk] == c.j) kb = kk;
        if (kb < 0) p.free.push_back(static_cast<int>(p.k.size()));
        p.k.push_back(kb);
      }
    }
  };
  // (on the OpenMP style's threads: each a range of entries, the parts
  // joined in order, so the same arrays as one thread's)
  const int nparts = (nthreads > 1 && inum > 4096) ? nthreads : 1;
  std::vector<Part> parts(nparts);
  if (nparts == 1) {
    // (one part: the arrays themselves, their capacity kept between updates)
    j.clear();
    d.clear();
    k.clear();
    free.clear();
    parts[0].j.swap(j);
    parts[0].d.swap(d);
    parts[0].k.swap(k);
    parts[0].free.swap(free);
  }
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nparts) if (nparts > 1) schedule(static, 1)
#endif
  for (int t = 0; t < nparts; t++)
    entries(PeriShale::share_begin(inum, t, nparts), PeriShale::share_begin(inum, t + 1, nparts),
            parts[t]);
  if (nparts == 1) {
    j.swap(parts[0].j);
    d.swap(parts[0].d);
    k.swap(parts[0].k);
    free.swap(parts[0].free);
  } else {
    j.clear();
    d.clear();
    k.clear();
    free.clear();
    for (int t = 0; t < nparts; t++) {
      const int from = PeriShale::share_begin(inum, t, nparts);
      const int to = PeriShale::share_begin(inum, t + 1, nparts);
      const int base = static_cast<int>(j.size()), fbase = static_cast<int>(free.size());
      for (int ii = from; ii < to; ii++) {
        first[ii] += base;
        free_first[ii] += fbase;
      }
      const Part &p = parts[t];
      j.insert(j.end(), p.j.begin(), p.j.end());
      d.insert(d.end(), p.d.begin(), p.d.end());
      k.insert(k.end(), p.k.begin(), p.k.end());
      for (int q : p.free) free.push_back(base + q);
    }
  }
  first[inum] = static_cast<int>(j.size());
  free_first[inum] = static_cast<int>(free.size());
}

double PairPeriShaleContact::memory_usage() const
{
  return (first.capacity() + j.capacity() + k.capacity() + free_first.capacity() + free.capacity() +
          nbroken.capacity()) *
      sizeof(int) +
      d.capacity() * sizeof(double);
}
