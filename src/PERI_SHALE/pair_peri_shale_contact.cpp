/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Contact of pair peri/shale (keyword contact): the candidate pairs,
   rebuilt at re-neighboring. The force loop is contact_kernel() in
   pair_peri_shale_kernel.h, shared with the OpenMP style.
------------------------------------------------------------------------- */

#include "pair_peri_shale.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "neigh_list.h"
#include "neighbor.h"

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

void PairPeriShale::update_contact_list()
{
  if (neighbor->ago != 0 && contact_ncalls == neighbor->ncalls &&
      static_cast<int>(contact_first.size()) == list->inum + 1)
    return;
  contact_ncalls = neighbor->ncalls;

  double **x = atom->x;
  double **x0 = atom->x0;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double dmax = 1.35 * contact_dx;
  const double reach = dmax + neighbor->skin;
  const double reachsq = reach * reach;
  const int inum = list->inum;

  // (full list: each particle sums its own contacts, in the canonical order
  // of the reference vectors to its candidates, as the bonds do)
  struct Cand {
    double d[3];
    tagint tag;
    int j;
  };
  std::vector<Cand> cands;
  contact_first.resize(inum + 1);
  contact_free_first.resize(inum + 1);
  contact_nbroken.resize(inum);
  contact_j.clear();
  contact_d.clear();
  contact_k.clear();
  contact_free.clear();
  const int *npartner = bonds->npartner_of();
  const int *nbroken = bonds->nbroken_of();
  int *const *jlocal = bonds->partner_index();
  for (int ii = 0; ii < inum; ii++) {
    contact_first[ii] = static_cast<int>(contact_j.size());
    contact_free_first[ii] = static_cast<int>(contact_free.size());
    const int i = list->ilist[ii];
    contact_nbroken[ii] = nbroken[i];
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    cands.clear();
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (bmodel.peak_modulus(type[i], type[j]) <= 0.0) continue;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      if (delx * delx + dely * dely + delz * delz >= reachsq) continue;
      Cand c{{x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]}, tag[j], j};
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
      contact_j.push_back(c.j);
      contact_d.push_back(MIN(0.9 * r0ref, dmax));
      int kb = -1;
      for (int k = 0; k < npartner[i] && kb < 0; k++)
        if (jlocal[i][k] == c.j) kb = k;
      if (kb < 0) contact_free.push_back(static_cast<int>(contact_k.size()));
      contact_k.push_back(kb);
    }
  }
  contact_first[inum] = static_cast<int>(contact_j.size());
  contact_free_first[inum] = static_cast<int>(contact_free.size());
}
