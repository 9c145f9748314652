/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Building the bond families (see peri_shale_family_builder.h).
------------------------------------------------------------------------- */

#include "peri_shale_family_builder.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "modify.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_entry_constants.h"
#include "peri_shale_family_shaper.h"
#include "peri_shale_geometry.h"
#include "peri_shale_lps.h"
#include "peri_shale_surface.h"

#include <algorithm>
#include <climits>
#include <cmath>
// (malloc_trim: the neighbor list's pages back to the system)
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

namespace {
// the canonical order of a particle's candidates: by the reference vector
// to the partner, then the partner's ID
template <class C> bool canonical_before(const C &a, const C &b)
{
  if (a.d[0] != b.d[0]) return a.d[0] < b.d[0];
  if (a.d[1] != b.d[1]) return a.d[1] < b.d[1];
  if (a.d[2] != b.d[2]) return a.d[2] < b.d[2];
  return a.tag < b.tag;
}
}    // namespace

void PeriShaleFamilyBuilder::minimum_image(double *d) const
{
  PeriShale::periodic_minimum_image(d, in.ref_prd, domain->periodicity);
}

/* ----------------------------------------------------------------------
   what would make the list miss bonds
------------------------------------------------------------------------- */

void PeriShaleFamilyBuilder::check_list(NeighList *) const
{
  // the families come from a neighbor list: an excluded pair would silently
  // get no bond (two plies with neigh_modify exclude type 1 2 would not be
  // bonded at all)
  if (neighbor->exclude)
    error->all(FLERR,
               "Pair style peri/shale: neigh_modify exclude is set before the bond families "
               "exist; they are built from the neighbor list, so the excluded pairs would get "
               "no bond. Remove the exclusion, or set it after the first run (it then only "
               "switches contact off between the excluded particles)");
  if (neighbor->includegroup)
    error->all(FLERR,
               "Pair style peri/shale: neigh_modify include is set before the bond families "
               "exist; they are built from the neighbor list, so particles outside the group "
               "would get no bonds (remove it)");
  check_displacement_room();
  // (partner IDs are kept in ints)
  const tagint maxid = atom->map_tag_max;
  if (maxid >= static_cast<tagint>(MAXSMALLINT))
    error->all(FLERR,
               "Pair style peri/shale: atom ID {} is too large; the bond lists store partner "
               "IDs up to {} (renumber with reset_atoms id)",
               maxid, MAXSMALLINT - 1);
}

/* ----------------------------------------------------------------------
   the families' neighbor list is built on the current positions, the
   families on the reference ones: the list reaches the skin beyond the
   horizon, so two particles moved apart by more than that since their
   reference positions (displace_atoms, change_box ... remap before the
   first run) would miss their bond: warn when the displacements allow it
------------------------------------------------------------------------- */

void PeriShaleFamilyBuilder::check_displacement_room() const
{
  double **x = atom->x;
  double **x0 = atom->x0;
  double umax = 0.0;
  tagint who = MAXTAGINT;
  for (int i = 0; i < atom->nlocal; i++) {
    double d[3] = {x[i][0] - x0[i][0], x[i][1] - x0[i][1], x[i][2] - x0[i][2]};
    PeriShale::periodic_minimum_image(d, domain->prd, domain->periodicity);
    const double u = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    if (u > umax) umax = u;
  }
  double uall = 0.0;
  MPI_Allreduce(&umax, &uall, 1, MPI_DOUBLE, MPI_MAX, world);
  const double room = in.list_cutoff - in.horizon;
  if (!(2.0 * uall > room)) return;
  for (int i = 0; i < atom->nlocal; i++) {
    double d[3] = {x[i][0] - x0[i][0], x[i][1] - x0[i][1], x[i][2] - x0[i][2]};
    PeriShale::periodic_minimum_image(d, domain->prd, domain->periodicity);
    if (sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) == uall) who = MIN(who, atom->tag[i]);
  }
  tagint whoall = MAXTAGINT;
  MPI_Allreduce(&who, &whoall, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  // (a bound: a uniform compression moves particles far but brings
  // neighbors closer, so this warns, it does not stop)
  if (comm->me == 0)
    error->warning(FLERR,
                   "Pair style peri/shale: particle {} is {:.6g} m from its reference position "
                   "when the bond families are built; two particles moved apart by more than the "
                   "neighbor skin {:.6g} m since their reference positions would not find their "
                   "bond. If the body was stretched before the first run, raise the skin "
                   "(neighbor command) above {:.6g} m for that run, or build the bonds (run 0) "
                   "before moving the particles",
                   whoall, uall, room, 2.0 * uall);
}

/* ----------------------------------------------------------------------
   particle i's candidates into row: every partner within the horizon
   whose type forms bonds, in the canonical order, duplicates (periodic
   images of one partner) dropped
------------------------------------------------------------------------- */

void PeriShaleFamilyBuilder::gather(int i, std::vector<Candidate> &row, bool canonical) const
{
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  double **x0 = atom->x0;
  const PeriShale::BondModel &model = *in.model;
  const double cut = in.horizon * (1.0 + 1.0e-10);    // lattice points exactly on the horizon bond
  const int *jlist = nlist->firstneigh[i];
  const int jnum = nlist->numneigh[i];
  row.clear();
  for (int jj = 0; jj < jnum; jj++) {
    const int j = jlist[jj] & NEIGHMASK;
    if (!model.forms_bonds(type[j])) continue;
    Candidate cd;
    for (int d = 0; d < 3; d++) cd.d[d] = x0[j][d] - x0[i][d];
    minimum_image(cd.d);
    cd.r = PeriShale::bond_vector_length(cd.d);
    if (cd.r > cut || cd.r == 0.0) continue;
    cd.tag = tag[j];
    cd.j = j;
    row.push_back(cd);
  }
  if (!canonical) return;
  std::sort(row.begin(), row.end(), canonical_before<Candidate>);
  std::size_t n = 0;
  for (std::size_t k = 0; k < row.size(); k++)
    if (k == 0 || row[k].tag != row[n - 1].tag) row[n++] = row[k];
  row.resize(n);
}

/* ----------------------------------------------------------------------
   the checks, the list, each particle's candidates counted (the rows'
   length: the largest count on any rank)
------------------------------------------------------------------------- */

int PeriShaleFamilyBuilder::collect(NeighList *list, const Inputs &inputs)
{
  in = inputs;
  nlist = list;
  check_list(list);
  neighbor->build_one(list);

  cracks.clear();
  for (auto *f : modify->get_fix_list())
    if (auto *shaper = dynamic_cast<const PeriShaleFamilyShaper *>(f))
      if (shaper->cuts_bonds()) cracks.push_back(shaper);
  const std::size_t ncr = cracks.size();
  cut_by.assign(4 * ncr, 0);
  for (std::size_t c = 0; c < ncr; c++) cut_by[2 * ncr + c] = MAXTAGINT;

  // (the count needs no canonical order unless one partner can appear
  // twice, as two periodic images within the list's reach: a periodic box
  // shorter than twice its cutoff, or a triclinic one)
  bool images = domain->triclinic != 0;
  for (int c = 0; c < domain->dimension; c++)
    if (domain->periodicity[c] && !(domain->prd[c] > 2.0 * in.list_cutoff * (1.0 + 1.0e-6)))
      images = true;
  int localmax = 0;
  const int inum = list->inum;
  const int nthreads = comm->nthreads;
  (void) nthreads;
  // (each particle's count on its own: on the OpenMP style's threads too)
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads) if (nthreads > 1 && inum > 4096) reduction(max \
                                                                                      : localmax)
#endif
  {
    std::vector<Candidate> row;
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
    for (int ii = 0; ii < inum; ii++) {
      const int i = list->ilist[ii];
      if (!in.model->forms_bonds(atom->type[i])) continue;
      gather(i, row, images);
      localmax = MAX(localmax, static_cast<int>(row.size()));
    }
  }
  int globalmax = 0;
  MPI_Allreduce(&localmax, &globalmax, 1, MPI_INT, MPI_MAX, world);
  return globalmax;
}

/* ----------------------------------------------------------------------
   is the bond from reference position xi along d cut by a pre-crack?
   (counts the bond against every crack fix that cuts it)
------------------------------------------------------------------------- */

int PeriShaleFamilyBuilder::verdict(const double *xi, const double *d, bigint *counts) const
{
  if (cracks.empty()) return BOND;
  const double q[3] = {xi[0] + d[0], xi[1] + d[1], xi[2] + d[2]};
  int state = BOND;
  for (std::size_t c = 0; c < cracks.size(); c++) {
    if (cracks[c]->end_on_bond(xi, q)) counts[3 * cracks.size() + c]++;
    if (cracks[c]->cuts(xi, q)) {
      counts[c]++;
      if (cracks[c]->keeps_cut_bonds())
        state = CUT_BROKEN;
      else if (cracks[c]->counts_in_damage() && state != CUT_BROKEN)
        state = CUT_COUNTED;
      else if (state == BOND)
        state = CUT_IGNORED;
    }
  }
  return state;
}

/* ---------------------------------------------------------------------- */

double PeriShaleFamilyBuilder::reference_extent() const
{
  double **x0 = atom->x0;
  double ext[6] = {HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL, HUGE_VAL}, extall[6];
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++) {
      ext[d] = MIN(ext[d], x0[i][d]);
      ext[3 + d] = MIN(ext[3 + d], -x0[i][d]);
    }
  MPI_Allreduce(ext, extall, 6, MPI_DOUBLE, MPI_MIN, world);
  double extent = 0.0;
  for (int d = 0; d < 3; d++) {
    const double len = -extall[3 + d] - extall[d];
    if (std::isfinite(len)) extent += len * len;
  }
  return sqrt(extent);
}

/* ---------------------------------------------------------------------- */

void PeriShaleFamilyBuilder::report(const Totals &local, int maxpartner) const
{
  bigint nbonds = 0, nmat = 0, ncut = 0;
  MPI_Allreduce(&local.cut, &ncut, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const std::size_t ncr = cracks.size();
  std::vector<bigint> cut_by_all(4 * ncr, 0);
  if (!cracks.empty()) {
    const int nc = static_cast<int>(ncr);
    MPI_Allreduce(cut_by.data(), cut_by_all.data(), 2 * nc, MPI_LMP_BIGINT, MPI_SUM, world);
    MPI_Allreduce(cut_by.data() + 2 * nc, cut_by_all.data() + 2 * nc, nc, MPI_LMP_BIGINT, MPI_MIN,
                  world);
    MPI_Allreduce(cut_by.data() + 3 * nc, cut_by_all.data() + 3 * nc, nc, MPI_LMP_BIGINT, MPI_SUM,
                  world);
  }
  int nmin = 0;
  MPI_Allreduce(&local.entries, &nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&local.particles, &nmat, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&local.min_entries, &nmin, 1, MPI_INT, MPI_MIN, world);
  bigint nkept = 0;
  MPI_Allreduce(&local.kept, &nkept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0) {
    const double mean = nmat ? static_cast<double>(nbonds) / nmat : 0.0;
    utils::logmesg(lmp,
                   "PERI_SHALE bond families: {} particles, {} bonds ({} entries, per particle: "
                   "mean {:.2f}, min {}, max {})\n",
                   nmat, nbonds / 2, nbonds, mean, nmat ? nmin : 0, maxpartner);
    if (!cracks.empty() && nkept == 0)
      utils::logmesg(lmp, "PERI_SHALE pre-cracks: {} bonds not created ({} fixes)\n", ncut / 2,
                     cracks.size());
    else if (!cracks.empty())
      utils::logmesg(lmp,
                     "PERI_SHALE pre-cracks: {} bonds not created, {} created broken (bonds "
                     "broken: a fluid can fill them; {} fixes)\n",
                     ncut / 2, nkept / 2, cracks.size());
    // a pre-crack is a cut of zero width: with contact, its faces touch as
    // soon as the body around them is compressed or expands sideways
    if (!cracks.empty() && in.contact)
      utils::logmesg(lmp,
                     "PERI_SHALE pre-cracks with contact: their faces are in contact from the "
                     "start (closed, frictionless cracks: particles on the two sides repel "
                     "once closer than their contact distance); for an open notch delete the "
                     "particles of a band along it (fix peri/shale/crack doc page)\n");
    for (std::size_t c = 0; c < cracks.size(); c++)
      if (cut_by_all[c] == 0)
        error->warning(FLERR,
                       "Fix peri/shale/crack {} cuts no bond: its cracks miss the body (they "
                       "are in box units, reference positions)",
                       cracks[c]->shaper_id());
    for (std::size_t c = 0; c < cracks.size(); c++)
      if (cut_by_all[ncr + c] > 0)
        error->warning(FLERR,
                       "Fix peri/shale/crack {}: {} particles lie on its cracks (e.g. ID {}); "
                       "their bonds cross none of its sides and stay, so a crack along a row of "
                       "particles cuts about half the bonds of one between rows: shift it by half "
                       "a spacing",
                       cracks[c]->shaper_id(), cut_by_all[ncr + c], cut_by_all[2 * ncr + c]);
    // (each bond was looked at from both of its ends)
    for (std::size_t c = 0; c < cracks.size(); c++)
      if (cut_by_all[3 * ncr + c] > 0)
        error->warning(FLERR,
                       "Fix peri/shale/crack {}: {} bonds pass through an end of its cracks; "
                       "whether such a bond is cut is round-off's choice (a quarter spacing "
                       "of crack length per end): move the ends off them by a small fraction "
                       "of the spacing (e.g. 1e-4 dx)",
                       cracks[c]->shaper_id(), cut_by_all[3 * ncr + c] / 2);
  }
  if (nbonds == 0 && nmat > 0)
    error->all(FLERR,
               "Pair peri/shale: no bonds were created; the horizon {} m must be larger than "
               "the particle spacing",
               in.horizon);
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   list entry ii's row from its candidates and their verdicts
------------------------------------------------------------------------- */

void PeriShaleFamilyBuilder::fill_row(const Rows &rows, int ii, const std::vector<Candidate> &row,
                                      const std::vector<int> &states, Totals &totals, int &nmin)
{
  const int i = nlist->ilist[ii];
  const tagint *tag = atom->tag;
  const double *vfrac = atom->vfrac;
  double **x0 = atom->x0;
  const std::size_t ncr = cracks.size();
  if (!in.model->forms_bonds(atom->type[i])) return;
  for (std::size_t c = 0; c < ncr; c++)
    if (cracks[c]->touches(x0[i])) {
      cut_by[ncr + c]++;
      cut_by[2 * ncr + c] = MIN(cut_by[2 * ncr + c], static_cast<bigint>(tag[i]));
    }
  int n = 0;
  double vf = 0.0, vp = 0.0, wv = 0.0;
  for (std::size_t q = 0; q < row.size(); q++) {
    const Candidate &cd = row[q];
    const double v = vfrac[cd.j];
    if (rows.weighted)
      wv += PeriShale::lps_influence(cd.r, in.horizon) * cd.r * cd.r * v * rows.inv_thickness;
    const int state = states[q];
    if (rows.surface)
      PeriShale::add_surface_moments(rows.dim, cd.d, v * rows.inv_thickness, in.horizon,
                                     rows.surface + 3 * i);
    if (state == BOND || state == CUT_BROKEN) {
      // (a pre-crack that keeps its bonds: an entry broken from the start)
      rows.link[i][n] = static_cast<int>(state == BOND ? tag[cd.j] : -tag[cd.j]);
      rows.constants->set_xi(i, n, cd.r);
      n++;
      vf += v;
      if (state == CUT_BROKEN) totals.kept++;
    } else {
      totals.cut++;
      if (state == CUT_COUNTED) {
        vf += v;
        vp += v;
      }
    }
  }
  if (rows.surface) rows.full[i] = static_cast<int>(row.size()) == rows.nfull ? 1 : 0;
  rows.npartner[i] = n;
  rows.vfamily[i] = vf;
  if (rows.weighted) rows.weighted[i] = wv;
  rows.vprecut[i] = vp;
  totals.entries += n;
  totals.particles++;
  nmin = std::min(nmin, n);
}

/* ---------------------------------------------------------------------- */

PeriShaleFamilyBuilder::Totals PeriShaleFamilyBuilder::fill(const Rows &rows)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  double **x0 = atom->x0;
  const std::size_t ncr = cracks.size();
  Totals totals;
  int nmin = INT_MAX;
  for (int i = 0; i < nlocal; i++) {
    rows.tag0[i] = tag[i];
    rows.npartner[i] = 0;
    rows.vfamily[i] = rows.vprecut[i] = 0.0;
    if (rows.weighted) rows.weighted[i] = 0.0;
    if (rows.surface) {
      for (int k = 0; k < 3; k++) rows.surface[3 * i + k] = 0.0;
      rows.full[i] = 0;
    }
  }
  // in chunks of particles: their candidates and each candidate's verdict
  // on the OpenMP style's threads (each particle's own; the counts per
  // thread, added up), then the rows filled in order on one thread (the
  // shared lengths' table numbers its pairs in that order)
  const int inum = nlist->inum;
  const int nthreads = comm->nthreads;
  const int nparts = (nthreads > 1 && inum > 4096) ? nthreads : 1;
  constexpr int CHUNK = 4096;
  std::vector<std::vector<Candidate>> chunk_rows(std::min(CHUNK, std::max(inum, 1)));
  std::vector<std::vector<int>> chunk_states(chunk_rows.size());
  std::vector<bigint> counts(static_cast<std::size_t>(nparts) * 4 * ncr, 0);
  for (int c0 = 0; c0 < inum; c0 += CHUNK) {
    const int c1 = std::min(inum, c0 + CHUNK);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nparts) if (nparts > 1)
#endif
    {
      int tid = 0;
#if defined(_OPENMP)
      tid = omp_get_thread_num();
#endif
      bigint *mine = counts.data() + static_cast<std::size_t>(tid) * 4 * ncr;
#if defined(_OPENMP)
#pragma omp for schedule(static)
#endif
      for (int ii = c0; ii < c1; ii++) {
        const int i = nlist->ilist[ii];
        std::vector<Candidate> &row = chunk_rows[ii - c0];
        std::vector<int> &states = chunk_states[ii - c0];
        row.clear();
        states.clear();
        if (!in.model->forms_bonds(type[i])) continue;
        gather(i, row);
        for (const Candidate &cd : row) states.push_back(verdict(x0[i], cd.d, mine));
      }
    }
    for (int ii = c0; ii < c1; ii++)
      fill_row(rows, ii, chunk_rows[ii - c0], chunk_states[ii - c0], totals, nmin);
  }
  for (int t = 0; t < nparts; t++)
    for (std::size_t c = 0; c < ncr; c++) {
      cut_by[c] += counts[static_cast<std::size_t>(t) * 4 * ncr + c];
      cut_by[3 * ncr + c] += counts[static_cast<std::size_t>(t) * 4 * ncr + 3 * ncr + c];
    }
  totals.min_entries = nmin;
  std::vector<std::vector<Candidate>>().swap(chunk_rows);
  std::vector<std::vector<int>>().swap(chunk_states);
  // the list is done with: its pages go back (one page is kept; a list
  // copied from another has none of its own)
  if (nlist->ipage && !nlist->copy)
    for (int t = 0; t < comm->nthreads; t++)
      nlist->ipage[t].init(neighbor->oneatom, neighbor->pgsize);
      // (and back to the system: glibc keeps freed pages of this size in its
      // heap, where nothing of the run reuses them - 0.38 GB of 1.03 per rank
      // at a million particles on 2 ranks, resident until the end)
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
  return totals;
}
