/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "fix_peri_shale_bonds.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_crack.h"
#include "fix_peri_shale_timestep.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_peri_shale.h"
#include "peri_shale_physics.h"
#include "update.h"

#include <climits>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds::FixPeriShaleBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), built_flag(0), maxpartner(1), npartner(nullptr), partner(nullptr),
    r0(nullptr), jlocal(nullptr), vfamily(nullptr), vprecut(nullptr), nofail(nullptr),
    nown(nullptr), nbroken(nullptr), nintact(nullptr), vintact(nullptr), nofail_active(0),
    dissipated_local(0.0), dissipated_restart(0.0), lost_local(0), lost_restart(0), list(nullptr),
    pair(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "Fix {} is internal to pair peri/shale and takes no arguments", style);
  comm_forward = 1;
  restart_global = 1;
  restart_peratom = 1;
  maxexchange_dynamic = 1;
  maxexchange = 0;
  create_attribute = 1;

  grow_arrays(atom->nmax);
  ensure_rows(atom->nlocal);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds::~FixPeriShaleBonds()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(partner);
  memory->destroy(r0);
  memory->destroy(jlocal);
  memory->destroy(vfamily);
  memory->destroy(nofail);
  memory->destroy(vprecut);
  memory->destroy(nown);
  memory->destroy(nbroken);
  memory->destroy(nintact);
  memory->destroy(vintact);
}

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds *FixPeriShaleBonds::find(LAMMPS *lmp, const std::string &who)
{
  FixPeriShaleBonds *bonds = nullptr;
  for (auto *f : lmp->modify->get_fix_by_style(ID))
    if (!bonds) bonds = dynamic_cast<FixPeriShaleBonds *>(f);
  if (!bonds || !dynamic_cast<PairPeriShale *>(lmp->force->pair))
    lmp->error->all(FLERR, "{} requires pair style peri/shale", who);
  return bonds;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::setmask()
{
  return POST_NEIGHBOR | MIN_POST_NEIGHBOR;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::init()
{
  pair = dynamic_cast<PairPeriShale *>(force->pair);
  if (!pair) error->all(FLERR, "Fix {} requires pair style peri/shale", style);
  if (!built_flag) neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  maxexchange = 2 * maxpartner + 5;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   first setup of a run: build the families once (before the first force
   call, so step 0 already has them), then refresh local partner indices
------------------------------------------------------------------------- */

void FixPeriShaleBonds::setup_post_neighbor()
{
  if (!built_flag) build_families();
  refresh_local_indices();
  // no-fail zones are marked anew by the load fixes at every setup
  for (int i = 0; i < atom->nmax; i++) nofail[i] = 0;
  nofail_active = 0;
  check_timestep();
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::post_neighbor()
{
  refresh_local_indices();
  if (nofail_active) comm->forward_comm(this);
}

/* ----------------------------------------------------------------------
   no-fail zone: bonds with an end on a marked particle never break
------------------------------------------------------------------------- */

void FixPeriShaleBonds::mark_nofail(int i)
{
  nofail[i] = 1;
}

void FixPeriShaleBonds::activate_nofail()
{
  int any = 0, local = 0;
  for (int i = 0; i < atom->nlocal; i++) local |= nofail[i];
  MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, world);
  nofail_active = any;
  if (nofail_active) comm->forward_comm(this);
}

int FixPeriShaleBonds::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  for (int k = 0; k < n; k++) buf[k] = nofail[list[k]];
  return n;
}

void FixPeriShaleBonds::unpack_forward_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) nofail[first + k] = static_cast<int>(buf[k]);
}

/* ----------------------------------------------------------------------
   stable time step (Silling and Askari 2005) from the intact bonds
------------------------------------------------------------------------- */

double FixPeriShaleBonds::stable_timestep() const
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const double *rmass = atom->rmass;
  const double inv_h = pair->inv_thickness();
  const double delta = pair->horizon();
  double dtmin = HUGE_VAL;
  for (int i = 0; i < nlocal; i++) {
    double sum = 0.0;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = jlocal[i][k];
      if (partner[i][k] <= 0 || j < 0) continue;
      const double xi = r0[i][k];
      const double c = PeriShale::conical_kernel(pair->peak_modulus(type[i], type[j]), xi, delta);
      sum += vfrac[j] * inv_h * c / xi;
    }
    if (sum > 0.0) dtmin = MIN(dtmin, PeriShale::stable_time_step(rmass[i], sum));
  }
  double all = HUGE_VAL;
  MPI_Allreduce(&dtmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

void FixPeriShaleBonds::check_timestep()
{
  const double dtcrit = stable_timestep();
  last_dtcrit = dtcrit;
  for (auto *f : modify->get_fix_by_style("^peri/shale/timestep"))
    dynamic_cast<FixPeriShaleTimestep *>(f)->apply(dtcrit);
  if (!std::isfinite(dtcrit)) return;
  const double dt = update->dt;
  const double safety = pair->timestep_safety();
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE stable time step: dt_crit = {:.6g} s; timestep {:.6g} s = "
                   "{:.4g} dt_crit\n",
                   dtcrit, dt, dt / dtcrit);
  if (dt > safety * dtcrit) {
    const auto mesg = fmt::format("Pair peri/shale: timestep {:.6g} s exceeds {} x the stable "
                                  "time step {:.6g} s (Silling and Askari); the run is unstable",
                                  dt, safety, dtcrit);
    if (pair->timestep_check() == PairPeriShale::TIMESTEP_ERROR) error->all(FLERR, mesg);
    if (pair->timestep_check() == PairPeriShale::TIMESTEP_WARN && comm->me == 0)
      error->warning(FLERR, mesg);
  }
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::reference_minimum_image(double *d) const
{
  for (int k = 0; k < 3; k++)
    if (domain->periodicity[k] && ref_prd[k] > 0.0)
      d[k] -= ref_prd[k] * std::round(d[k] / ref_prd[k]);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::build_families()
{
  neighbor->build_one(list);
  for (int k = 0; k < 3; k++) ref_prd[k] = domain->prd[k];

  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  double **x0 = atom->x0;
  const double delta = pair->horizon();
  const double cut = delta * (1.0 + 1.0e-10);    // lattice points exactly on the horizon bond

  std::vector<FixPeriShaleCrack *> cracks;
  for (auto *f : modify->get_fix_by_style("^peri/shale/crack"))
    cracks.push_back(dynamic_cast<FixPeriShaleCrack *>(f));
  bigint ncut_local = 0;
  std::vector<tagint> cut_tags;

  // count partners first, to size the arrays once

  int localmax = 0;
  std::vector<int> count(nlocal, 0);
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!pair->has_material(type[i])) continue;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!pair->has_material(type[j])) continue;
      double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
      reference_minimum_image(d);
      const double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r <= cut && r > 0.0 && bond_state(x0[i], d, cracks) == BOND) count[i]++;
      // (several periodic images of one partner may be listed: counted in
      // excess here, de-duplicated below)
    }
    localmax = MAX(localmax, count[i]);
  }
  int globalmax = 0;
  MPI_Allreduce(&localmax, &globalmax, 1, MPI_INT, MPI_MAX, world);
  reallocate_partners(MAX(globalmax, 1));
  ensure_rows(nlocal);

  bigint nbonds_local = 0;
  int nmin_local = INT_MAX;
  for (int i = 0; i < nlocal; i++) {
    npartner[i] = 0;
    vfamily[i] = 0.0;
    vprecut[i] = 0.0;
  }
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    if (!pair->has_material(type[i])) continue;
    const int *jlist = list->firstneigh[i];
    const int jnum = list->numneigh[i];
    cut_tags.clear();
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!pair->has_material(type[j])) continue;
      double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
      reference_minimum_image(d);
      const double r = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r > cut || r == 0.0) continue;
      // one bond per partner, whichever periodic image the list holds
      bool seen = false;
      for (int k = 0; k < npartner[i] && !seen; k++) seen = (partner[i][k] == tag[j]);
      for (std::size_t k = 0; k < cut_tags.size() && !seen; k++) seen = (cut_tags[k] == tag[j]);
      if (seen) continue;
      const int state = bond_state(x0[i], d, cracks);
      if (state == BOND) {
        const int k = npartner[i]++;
        partner[i][k] = tag[j];
        r0[i][k] = r;
        vfamily[i] += vfrac[j];
      } else {
        ncut_local++;
        cut_tags.push_back(tag[j]);
        if (state == CUT_COUNTED) {
          vfamily[i] += vfrac[j];
          vprecut[i] += vfrac[j];
        }
      }
    }
    nbonds_local += npartner[i];
    nmin_local = MIN(nmin_local, npartner[i]);
  }

  built_flag = 1;
  maxexchange = 2 * maxpartner + 5;

  bigint nbonds = 0, nmat_local = 0, nmat = 0, ncut = 0;
  MPI_Allreduce(&ncut_local, &ncut, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  int nmin = 0;
  for (int i = 0; i < nlocal; i++)
    if (pair->has_material(type[i])) nmat_local++;
  MPI_Allreduce(&nbonds_local, &nbonds, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&nmat_local, &nmat, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&nmin_local, &nmin, 1, MPI_INT, MPI_MIN, world);
  double bytes_local = memory_usage(), bytes = 0.0;
  MPI_Allreduce(&bytes_local, &bytes, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const double mean = nmat ? static_cast<double>(nbonds) / nmat : 0.0;
    utils::logmesg(lmp,
                   "PERI_SHALE bond families: {} particles, {} bonds ({} entries, per particle: "
                   "mean {:.2f}, min {}, max {})\n",
                   nmat, nbonds / 2, nbonds, mean, nmat ? nmin : 0, maxpartner);
    if (nbonds > 0)
      utils::logmesg(lmp,
                     "PERI_SHALE bond lists: {:.3g} MB on all ranks, {:.1f} bytes per entry "
                     "(16 per slot; each row holds the longest family)\n",
                     bytes / 1048576.0, bytes / static_cast<double>(nbonds));
    if (!cracks.empty())
      utils::logmesg(lmp, "PERI_SHALE pre-cracks: {} bonds not created ({} fixes)\n", ncut / 2,
                     cracks.size());
  }
  if (nbonds == 0 && nmat > 0)
    error->warning(FLERR,
                   "Pair peri/shale: no bonds were created; is the horizon {} larger "
                   "than the particle spacing?",
                   delta);
}

/* ----------------------------------------------------------------------
   is the bond from reference position xi along d cut by a pre-crack?
------------------------------------------------------------------------- */

int FixPeriShaleBonds::bond_state(const double *xi, const double *d,
                                  const std::vector<FixPeriShaleCrack *> &cracks) const
{
  if (cracks.empty()) return BOND;
  const double q[3] = {xi[0] + d[0], xi[1] + d[1], xi[2] + d[2]};
  int state = BOND;
  for (const auto *c : cracks)
    if (c->cuts(xi, q)) {
      if (c->counts_in_damage()) return CUT_COUNTED;
      state = CUT_IGNORED;
    }
  return state;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::refresh_local_indices()
{
  // local index of every partner, then each particle's entries reordered
  // (stably) so that the bonds it computes come first: nown[i] entries,
  // intact, to a ghost or to a local particle with a larger tag (or lost).
  // The kernel loops over those only; the order only changes here, at
  // re-neighboring, when local indices change anyway.
  nrefresh++;
  ensure_rows(atom->nlocal);
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const double *vfrac = atom->vfrac;
  std::vector<tagint> t2(maxpartner);
  std::vector<double> r2(maxpartner);
  std::vector<int> j2(maxpartner);
  for (int i = 0; i < nlocal; i++) {
    const int n = npartner[i];
    for (int k = 0; k < n; k++) {
      const tagint t = partner[i][k];
      if (t <= 0) {
        jlocal[i][k] = -1;
        continue;
      }
      int j = atom->map(t);
      if (j >= 0) j = domain->closest_image(i, j);
      jlocal[i][k] = j;
    }
    int m = 0;
    for (int pass = 0; pass < 2; pass++) {
      for (int k = 0; k < n; k++) {
        const tagint t = partner[i][k];
        const int j = jlocal[i][k];
        const bool own = (t > 0) && (j < 0 || j >= nlocal || tag[j] > tag[i]);
        if (own != (pass == 0)) continue;
        t2[m] = t;
        r2[m] = r0[i][k];
        j2[m] = j;
        m++;
      }
      if (pass == 0) nown[i] = m;
    }
    int nb = 0, ni = 0;
    double vi = 0.0;
    for (int k = 0; k < n; k++) {
      partner[i][k] = t2[k];
      r0[i][k] = r2[k];
      jlocal[i][k] = j2[k];
      if (t2[k] <= 0) {
        nb++;
      } else if (j2[k] >= 0) {
        ni++;
        vi += vfrac[j2[k]];
      }
    }
    nbroken[i] = nb;
    nintact[i] = ni;
    vintact[i] = vi;
  }
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::damage(int i, bool grown_only) const
{
  const double vref = grown_only ? vfamily[i] - vprecut[i] : vfamily[i];
  return PeriShale::damage(intact_volume(i), vref);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::break_reverse_copy(int j, tagint itag, double vi)
{
  for (int k = 0; k < npartner[j]; k++)
    if (partner[j][k] == itag) {
      // (j's thread may read this entry at the same time under OpenMP; its
      // local index stays valid until the next re-neighboring)
#if defined(_OPENMP)
#pragma omp atomic write
#endif
      partner[j][k] = -itag;
      count_break(j, vi);
      return;
    }
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::dissipated_energy() const
{
  double e = 0.0;
  MPI_Allreduce(&dissipated_local, &e, 1, MPI_DOUBLE, MPI_SUM, world);
  return e + dissipated_restart;
}

/* ---------------------------------------------------------------------- */

bigint FixPeriShaleBonds::lost_bonds() const
{
  bigint n = 0;
  MPI_Allreduce(&lost_local, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return n + lost_restart;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::reallocate_partners(int newmax)
{
  // rows for the local atoms (and a little room for arrivals), keeping
  // their existing entries
  const int nlocal = atom->nlocal;
  const int nkeep = MIN(nrows, nlocal);
  const int nmax = MIN(nlocal + nlocal / 64 + 16, atom->nmax);
  tagint **p = nullptr;
  double **r = nullptr;
  int **jl = nullptr;
  memory->create(p, nmax, newmax, "peri/shale:partner");
  memory->create(r, nmax, newmax, "peri/shale:r0");
  memory->create(jl, nmax, newmax, "peri/shale:jlocal");
  const int ncopy = MIN(newmax, maxpartner);
  for (int i = 0; i < nkeep; i++) {
    const int n = MIN(npartner[i], ncopy);
    for (int k = 0; k < n; k++) {
      p[i][k] = partner[i][k];
      r[i][k] = r0[i][k];
      jl[i][k] = jlocal[i][k];
    }
    npartner[i] = n;
  }
  memory->destroy(partner);
  memory->destroy(r0);
  memory->destroy(jlocal);
  partner = p;
  r0 = r;
  jlocal = jl;
  maxpartner = newmax;
  // the per-particle numbers follow the rows
  nrows = nkeep;
  resize_numbers(nmax);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::grow_arrays(int nmax)
{
  // only the no-fail flag is needed for ghosts; everything else lives in
  // rows for local atoms, see ensure_rows()
  memory->grow(nofail, nmax, "peri/shale:nofail");
  for (int i = nmax_atoms; i < nmax; i++) nofail[i] = 0;
  nmax_atoms = MAX(nmax_atoms, nmax);
}

/* ----------------------------------------------------------------------
   rows (partner lists and per-particle numbers) for at least the first n
   atoms. LAMMPS's per-atom capacity (atom->nmax) also counts ghosts and
   grows in large chunks, and a row is maxpartner entries long, so rows are
   grown here, on demand, for local atoms only (never beyond atom->nmax).
   New rows start empty.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::ensure_rows(int n)
{
  if (n <= nrows) return;
  int want = MAX(n, nrows + nrows / 8 + 64);
  want = MIN(want, atom->nmax);
  want = MAX(want, n);
  memory->grow(partner, want, maxpartner, "peri/shale:partner");
  memory->grow(r0, want, maxpartner, "peri/shale:r0");
  memory->grow(jlocal, want, maxpartner, "peri/shale:jlocal");
  resize_numbers(want);
}

// the per-particle numbers of rows [0, n), new ones empty
void FixPeriShaleBonds::resize_numbers(int n)
{
  memory->grow(npartner, n, "peri/shale:npartner");
  memory->grow(vfamily, n, "peri/shale:vfamily");
  memory->grow(vprecut, n, "peri/shale:vprecut");
  memory->grow(nown, n, "peri/shale:nown");
  memory->grow(nbroken, n, "peri/shale:nbroken");
  memory->grow(nintact, n, "peri/shale:nintact");
  memory->grow(vintact, n, "peri/shale:vintact");
  for (int i = nrows; i < n; i++) clear_row(i);
  nrows = n;
}

void FixPeriShaleBonds::clear_row(int i)
{
  npartner[i] = 0;
  vfamily[i] = 0.0;
  vprecut[i] = 0.0;
  nown[i] = 0;
  nbroken[i] = 0;
  nintact[i] = 0;
  vintact[i] = 0.0;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::copy_arrays(int i, int j, int /*delflag*/)
{
  ensure_rows(j + 1);
  npartner[j] = npartner[i];
  for (int k = 0; k < npartner[i]; k++) {
    partner[j][k] = partner[i][k];
    r0[j][k] = r0[i][k];
    jlocal[j][k] = jlocal[i][k];
  }
  vfamily[j] = vfamily[i];
  vprecut[j] = vprecut[i];
  nofail[j] = nofail[i];
  nown[j] = nown[i];
  nbroken[j] = nbroken[i];
  nintact[j] = nintact[i];
  vintact[j] = vintact[i];
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::set_arrays(int i)
{
  // a new local atom: an empty row (LAMMPS calls this for created atoms)
  ensure_rows(i + 1);
  clear_row(i);
  nofail[i] = 0;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  buf[m++] = vfamily[i];
  buf[m++] = vprecut[i];
  buf[m++] = nofail[i];
  for (int k = 0; k < npartner[i]; k++) {
    buf[m++] = ubuf(partner[i][k]).d;
    buf[m++] = r0[i][k];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::unpack_exchange(int nlocal, double *buf)
{
  ensure_rows(nlocal + 1);
  int m = 0;
  npartner[nlocal] = static_cast<int>(buf[m++]);
  vfamily[nlocal] = buf[m++];
  vprecut[nlocal] = buf[m++];
  nofail[nlocal] = static_cast<int>(buf[m++]);
  for (int k = 0; k < npartner[nlocal]; k++) {
    partner[nlocal][k] = (tagint) ubuf(buf[m++]).i;
    r0[nlocal][k] = buf[m++];
    jlocal[nlocal][k] = -1;
  }
  return m;
}

/* ----------------------------------------------------------------------
   global state: built flag, max partners, dissipated energy, lost bonds
------------------------------------------------------------------------- */

void FixPeriShaleBonds::write_restart(FILE *fp)
{
  const double dissipated = dissipated_energy();
  const bigint lost = lost_bonds();
  if (comm->me == 0) {
    double list[8] = {2.0,
                      static_cast<double>(built_flag),
                      static_cast<double>(maxpartner),
                      dissipated,
                      ubuf(lost).d,
                      ref_prd[0],
                      ref_prd[1],
                      ref_prd[2]};
    int size = 8 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 8, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::restart(char *buf)
{
  auto *list = (double *) buf;
  const int version = static_cast<int>(list[0]);
  if (version != 2)
    error->all(FLERR, "Fix {}: restart file has unknown bond-family format {}", style, version);
  built_flag = static_cast<int>(list[1]);
  const int newmax = static_cast<int>(list[2]);
  if (newmax < 1)
    error->all(FLERR, "Fix {}: restart file has invalid partner count {}", style, newmax);
  // the energy dissipated before the restart is counted once, on rank 0
  dissipated_restart = (comm->me == 0) ? list[3] : 0.0;
  lost_restart = (comm->me == 0) ? (bigint) ubuf(list[4]).i : 0;
  for (int k = 0; k < 3; k++) ref_prd[k] = list[5 + k];
  dissipated_local = 0.0;
  lost_local = 0;
  reallocate_partners(newmax);
  maxexchange = 2 * maxpartner + 5;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_restart(int i, double *buf)
{
  int m = 0;
  buf[m++] = 2 * npartner[i] + 4;
  buf[m++] = npartner[i];
  buf[m++] = vfamily[i];
  buf[m++] = vprecut[i];
  for (int k = 0; k < npartner[i]; k++) {
    buf[m++] = ubuf(partner[i][k]).d;
    buf[m++] = r0[i][k];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::unpack_restart(int nlocal, int nth)
{
  ensure_rows(nlocal + 1);
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  const int n = static_cast<int>(extra[nlocal][m++]);
  if (n > maxpartner)
    error->one(FLERR, "Fix {}: restart atom has {} partners, more than the {} declared", style, n,
               maxpartner);
  npartner[nlocal] = n;
  vfamily[nlocal] = extra[nlocal][m++];
  vprecut[nlocal] = extra[nlocal][m++];
  for (int k = 0; k < n; k++) {
    partner[nlocal][k] = (tagint) ubuf(extra[nlocal][m++]).i;
    r0[nlocal][k] = extra[nlocal][m++];
    jlocal[nlocal][k] = -1;
  }
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::size_restart(int nlocal)
{
  return 2 * npartner[nlocal] + 4;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::maxsize_restart()
{
  return 2 * maxpartner + 4;
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::memory_usage()
{
  const double rows = nrows;
  double bytes = atom->nmax * sizeof(int);                   // no-fail flags
  bytes += rows * (4 * sizeof(int) + 3 * sizeof(double));    // per-particle numbers
  bytes += rows * maxpartner * (sizeof(tagint) + sizeof(double) + sizeof(int));    // entries
  return bytes;
}
