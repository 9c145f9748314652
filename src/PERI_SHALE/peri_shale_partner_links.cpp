/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The partner links of the bond rows (see peri_shale_partner_links.h).
------------------------------------------------------------------------- */

#include "peri_shale_partner_links.h"

#include "peri_shale_entry_constants.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

using namespace LAMMPS_NS;

namespace {
// doubles that hold n partner tags (restart files of format 5, migration)
constexpr bool TWO_TAGS_PER_DOUBLE = sizeof(tagint) == 4;
}    // namespace

int PeriShalePartnerLinks::id_words(int n)
{
  return TWO_TAGS_PER_DOUBLE ? (n + 1) / 2 : n;
}

bool PeriShalePartnerLinks::counts_changed() const
{
  return atom->nlocal != nlocal_refreshed || atom->nghost != nghost_refreshed;
}

void PeriShalePartnerLinks::to_tags(const PeriShaleLinkRows &r)
{
  if (!local) return;
  local = 0;
  const int n = MIN(r.nrows, atom->nlocal);
  const int nthreads = comm->nthreads;
  (void) nthreads;
  // (each row its own: on the OpenMP style's threads too, the same rows)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && n > 4096) schedule(static)
#endif
  for (int i = 0; i < n; i++) {
    int *l = r.link[i];
    for (int k = 0; k < r.npartner[i]; k++)
      if (l[k] >= 0) l[k] = static_cast<int>(r.tag0[l[k]]);
  }
}

bigint PeriShalePartnerLinks::refresh(const PeriShaleLinkRows &r)
{
  to_tags(r);
  nrefresh++;
  atoms_moved = 0;
  ghosts_rebuilt = 0;
  bigint lost = 0;
  const int nlocal = atom->nlocal;
  const int nthreads = comm->nthreads;
  (void) nthreads;
  // (each row its own; map() and closest_image() only read: on the OpenMP
  // style's threads too, the same rows and the same count)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && nlocal > 4096) \
    schedule(static) reduction(+ : lost)
#endif
  for (int i = 0; i < nlocal; i++) {
    const int n = r.npartner[i];
    int *l = r.link[i];
    for (int k = 0; k < n; k++) {
      const int t = l[k];
      if (t < 0) continue;
      int j = atom->map(t);
      if (j >= 0) j = domain->closest_image(i, j);
      if (j < 0) {
        l[k] = -t;
        lost++;
      } else {
        l[k] = j;
      }
    }
  }
  local = 1;
  nlocal_refreshed = nlocal;
  nghost_refreshed = atom->nghost;
  // the ghosts' IDs as the lists know them (here the atom IDs: the families
  // follow renumbering before this), for to_tags()
  const tagint *tag = atom->tag;
  for (int g = nlocal; g < nlocal + atom->nghost; g++) r.tag0[g] = tag[g];
  return lost;
}

/* ----------------------------------------------------------------------
   atom IDs changed since the partner lists were written (delete_atoms
   with compress yes, reset_atoms id, ...): translate every partner ID, by
   the old and new IDs of the local and ghost particles. A partner that is
   gone (deleted) or out of reach becomes a lost, broken entry.
------------------------------------------------------------------------- */

bigint PeriShalePartnerLinks::follow_renumbering(const PeriShaleLinkRows &r, tagint lost_partner,
                                                 const std::function<void()> &forward_ids)
{
  to_tags(r);
  tagint *tag0 = r.tag0;
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  int changed = 0, any = 0;
  for (int i = 0; i < nlocal; i++)
    if (tag0[i] != 0 && tag0[i] != tag[i]) changed = 1;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);

  // particles created since the families were built (create_atoms, or
  // read_data add) have none: say so, naming one (an impactor may be meant
  // to be free; a filled-in hole is not bonded to the body)
  bigint nnew = 0, allnew = 0;
  tagint first_new = MAXTAGINT, first_all = MAXTAGINT;
  for (int i = 0; i < nlocal; i++)
    if (tag0[i] == 0) {
      nnew++;
      first_new = MIN(first_new, tag[i]);
    }
  MPI_Allreduce(&nnew, &allnew, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&first_new, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (allnew > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair peri/shale: {} particles (e.g. ID {}) were created after the bond "
                   "families were built and have no bonds: they move as free particles (with "
                   "contact, if on). Bonds form only at the first run; to bond new particles "
                   "to the body, create them before it",
                   allnew, first_all);
  if (!any) {
    for (int i = 0; i < nlocal; i++) tag0[i] = tag[i];
    return 0;
  }

  forward_ids();
  const int nall = nlocal + atom->nghost;
  std::unordered_map<tagint, tagint> renamed;
  renamed.reserve(2 * nall);
  for (int i = 0; i < nall; i++)
    if (tag0[i] != 0) renamed[tag0[i]] = tag[i];

  bigint nrenamed = 0, nlost_intact = 0, nlost_broken = 0;
  for (int i = 0; i < nlocal; i++) {
    if (tag0[i] != 0 && tag0[i] != tag[i]) nrenamed++;
    for (int k = 0; k < r.npartner[i]; k++) {
      const tagint t = r.link[i][k];
      if (t == lost_partner) continue;
      const auto it = renamed.find(t > 0 ? t : -t);
      if (it != renamed.end()) {
        check_id_range(it->second);
        r.link[i][k] = static_cast<int>((t > 0) ? it->second : -it->second);
      } else {
        r.link[i][k] = static_cast<int>(lost_partner);
        if (t > 0) {
          nlost_intact++;
        } else {
          nlost_broken++;
        }
      }
    }
  }
  for (int i = 0; i < nlocal; i++) tag0[i] = tag[i];

  bigint counts[3] = {nrenamed, nlost_intact, nlost_broken}, all[3];
  MPI_Allreduce(counts, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: atom IDs changed since the bonds were built ({} particles "
                   "renumbered, e.g. by delete_atoms compress yes or reset_atoms id); the bond "
                   "families follow the new IDs ({} intact bond ends to particles that no longer "
                   "exist counted as lost)\n",
                   all[0], all[1]);
  return nlost_intact;
}

/* ----------------------------------------------------------------------
   the partner indices for a reader outside the force loop (computes): in
   a run they are those of the last re-neighboring. Between runs LAMMPS
   commands may have moved atoms (balance, write_restart, delete_atoms,
   displace_atoms, ...): after a rebuild of the ghosts (which also resets
   LAMMPS's ID map) the indices are looked up again from the partner IDs,
   without changing any bond state (a partner out of reach is only absent
   from this view; the next run's set-up decides); after atoms moved with
   no rebuild of the ghosts there is nothing valid to look up, and the
   reader stops with a message.
------------------------------------------------------------------------- */

void PeriShalePartnerLinks::for_reader(const PeriShaleLinkRows &r, const char *who)
{
  const int mine = ((atoms_moved || counts_changed()) && !ghosts_rebuilt) ? 1 : 0;
  int any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "{}: particles were moved, deleted or exchanged between ranks since the last "
               "run (balance, delete_atoms, displace_atoms, ...) and their bond partners are not "
               "known again until the next run's set-up; use 'run 0' first",
               who);
  // the ghosts were rebuilt (and LAMMPS's ID map with them): look the
  // partners up, if every intact one is there (nothing may change a bond's
  // state here: a partner out of reach is for the next set-up to decide)
  int absent = 0, anyabsent = 0;
  if (!local) {
    for (int i = 0; i < atom->nlocal && !absent; i++)
      for (int k = 0; k < r.npartner[i]; k++) {
        const int t = r.link[i][k];
        if (t > 0 && atom->map(t) < 0) absent = 1;
      }
  }
  MPI_Allreduce(&absent, &anyabsent, 1, MPI_INT, MPI_MAX, world);
  if (anyabsent)
    error->all(FLERR,
               "{}: some bond partners are out of reach of their particles' ranks since the "
               "last run (atoms were moved); use 'run 0' first",
               who);
  if (!local) {
    nrefresh++;
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < r.npartner[i]; k++)
        if (r.link[i][k] > 0) r.link[i][k] = domain->closest_image(i, atom->map(r.link[i][k]));
    local = 1;
  }
  nlocal_refreshed = atom->nlocal;
  nghost_refreshed = atom->nghost;
  atoms_moved = 0;
  ghosts_rebuilt = 0;
}

void PeriShalePartnerLinks::not_local() const
{
  error->one(FLERR,
             "Pair style peri/shale: particles were moved, deleted or exchanged between ranks "
             "before a 'run ... pre no' (which skips the set-up that finds the bond partners "
             "again); use 'pre yes' after such commands");
}

// partner IDs are kept in an int (with the broken ends' negated)
void PeriShalePartnerLinks::check_id_range(tagint t) const
{
  if (t >= static_cast<tagint>(MAXSMALLINT) || t < 0)
    error->one(FLERR,
               "Pair style peri/shale: atom ID {} is too large; the bond lists store partner "
               "IDs up to {} (renumber with reset_atoms id)",
               t, MAXSMALLINT - 1);
}

/* ----------------------------------------------------------------------
   the partner IDs of row i into buf (two 32-bit IDs to a double: a broken
   entry's negative ID makes a NaN pattern, which is only ever copied, never
   computed with); returns the doubles written. Unpacking marks the row's
   reference lengths as to be restored (NaN) at the next refresh.
------------------------------------------------------------------------- */

int PeriShalePartnerLinks::pack_ids(const PeriShaleLinkRows &r, int i, double *buf) const
{
  const int n = r.npartner[i];
  int m = 0;
  if (TWO_TAGS_PER_DOUBLE) {
    for (int k = 0; k < n; k += 2) {
      const uint64_t lo = static_cast<uint32_t>(partner_tag(r, i, k));
      const uint64_t hi = (k + 1 < n) ? static_cast<uint32_t>(partner_tag(r, i, k + 1)) : 0U;
      buf[m++] = ubuf(static_cast<int64_t>(lo | (hi << 32))).d;
    }
  } else {
    for (int k = 0; k < n; k++) buf[m++] = ubuf(partner_tag(r, i, k)).d;
  }
  return m;
}

int PeriShalePartnerLinks::unpack_ids(const PeriShaleLinkRows &r, int i, int n, const double *buf)
{
  int *t = r.link[i];
  int m = 0;
  if (TWO_TAGS_PER_DOUBLE) {
    for (int k = 0; k < n; k += 2) {
      const auto bits = static_cast<uint64_t>(ubuf(buf[m++]).i);
      t[k] = static_cast<int32_t>(bits & 0xffffffffU);
      if (k + 1 < n) t[k + 1] = static_cast<int32_t>(bits >> 32);
    }
  } else {
    for (int k = 0; k < n; k++) t[k] = static_cast<int>(ubuf(buf[m++]).i);
  }
  for (int k = 0; k < n; k++) r.constants->set_xi(i, k, std::numeric_limits<double>::quiet_NaN());
  if (n > 0) lengths_pending = 1;
  return m;
}
