/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   fix ID group peri/shale/load traction Tx Ty Tz keyword value ...
   fix ID group peri/shale/load pressure P face keyword value ...
     Tx, Ty, Tz, P = number (Pa) or v_name (equal-style variable, Pa)
     face = xlo, xhi, ylo, yhi, zlo or zhi (pressure pushes into the body)
     keywords: start t0 | ramp tr | layer L | nofail yes/no
------------------------------------------------------------------------- */

#include "fix_peri_shale_load.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_peri_shale.h"
#include "peri_shale_record.h"
#include "respa.h"
#include "update.h"
#include "variable.h"

#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;
using namespace FixConst;

static const char *FACES[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};

/* ---------------------------------------------------------------------- */

FixPeriShaleLoad::FixPeriShaleLoad(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), pressure_flag(0), face(-1), t0(0.0), tramp(0.0), layer(0.0),
    layer_used(0.0), nofail_flag(0), zone_marked(0), zone(nullptr), detach_warned(0), clock_set(0),
    clock_t0(0.0), clock_dt(0.0), clock_s0(0), have_prev(0), work(0.0), force_flag(0), pair(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix peri/shale/load", error);
  for (int d = 0; d < 3; d++) {
    tvalue[d] = 0.0;
    tvar[d] = -1;
    bnow[d] = bprev[d] = 0.0;
  }
  for (double &v : ftotal) v = 0.0;

  auto read_value = [&](int d, const char *word) {
    if (utils::strmatch(word, "^v_")) {
      tstr[d] = word + 2;
    } else {
      tvalue[d] = utils::numeric(FLERR, word, false, lmp);
    }
  };

  int iarg;
  if (strcmp(arg[3], "traction") == 0) {
    if (narg < 7) utils::missing_cmd_args(FLERR, "fix peri/shale/load traction", error);
    for (int d = 0; d < 3; d++) read_value(d, arg[4 + d]);
    if (domain->dimension == 2 && (tvalue[2] != 0.0 || !tstr[2].empty()))
      error->all(FLERR, "Fix {} traction: the z component must be 0 in 2d, got {}", style, arg[6]);
    iarg = 7;
  } else if (strcmp(arg[3], "pressure") == 0) {
    if (narg < 6) utils::missing_cmd_args(FLERR, "fix peri/shale/load pressure", error);
    pressure_flag = 1;
    read_value(0, arg[4]);
    for (int k = 0; k < 6; k++)
      if (strcmp(arg[5], FACES[k]) == 0) face = k;
    if (face < 0)
      error->all(FLERR, "Fix {} pressure face must be xlo, xhi, ylo, yhi, zlo or zhi, got {}",
                 style, arg[5]);
    if (domain->dimension == 2 && face >= 4)
      error->all(FLERR, "Fix {} pressure face {} does not exist in 2d", style, arg[5]);
    iarg = 6;
  } else {
    error->all(FLERR, "Fix {} needs 'traction Tx Ty Tz' or 'pressure P face', got {}", style,
               arg[3]);
  }

  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix peri/shale/load " + key, error);
    if (key == "start") {
      t0 = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    } else if (key == "ramp") {
      tramp = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (tramp < 0.0)
        error->all(FLERR, "Fix {} ramp must be >= 0 (s), got {}", style, arg[iarg + 1]);
    } else if (key == "layer") {
      layer = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(layer > 0.0))
        error->all(FLERR, "Fix {} layer must be > 0 (m), got {}", style, arg[iarg + 1]);
    } else if (key == "nofail") {
      nofail_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
    } else {
      error->all(FLERR, "Unknown fix {} keyword {} (expected start, ramp, layer, nofail)", style,
                 key);
    }
    iarg += 2;
  }

  scalar_flag = 1;
  vector_flag = 1;
  respa_level_support = 1;
  size_vector = 4;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  energy_global_flag = 1;
  virial_global_flag = virial_peratom_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 0;

  if (nofail_flag) {
    // the zone is per-atom state that moves with the atoms
    restart_peratom = 1;
    maxexchange = 1;
    create_attribute = 1;
    FixPeriShaleLoad::grow_arrays(atom->nmax);
    for (int i = 0; i < atom->nmax; i++) zone[i] = 0;
    atom->add_callback(Atom::GROW);
    atom->add_callback(Atom::RESTART);
  }
}

/* ---------------------------------------------------------------------- */

FixPeriShaleLoad::~FixPeriShaleLoad()
{
  if (nofail_flag) {
    atom->delete_callback(id, Atom::GROW);
    atom->delete_callback(id, Atom::RESTART);
  }
  memory->destroy(zone);
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleLoad::setmask()
{
  return POST_FORCE | POST_FORCE_RESPA | MIN_POST_FORCE | POST_RUN;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleLoad::init()
{
  pair = PairPeriShale::find(lmp, fmt::format("Fix {}", style));
  for (int d = 0; d < 3; d++) {
    if (tstr[d].empty()) continue;
    tvar[d] = input->variable->find(tstr[d].c_str());
    if (tvar[d] < 0) error->all(FLERR, "Fix {}: variable {} does not exist", style, tstr[d]);
    if (!input->variable->equalstyle(tvar[d]))
      error->all(FLERR, "Fix {}: variable {} is not equal-style", style, tstr[d]);
  }
  // the layer thickness is fixed at the first run (and kept in restart
  // files), so a later run without the lattice uses the same load
  if (layer > 0.0)
    layer_used = layer;
  else if (!(layer_used > 0.0))
    layer_used = pair->grid_spacing();
  if (!(layer_used > 0.0))
    error->all(FLERR, "Fix {}: cannot tell the layer thickness; give 'layer L'", style);
  // run_style respa: the load acts at the outermost level, with the pair
  // style (peridynamics has no fast forces to sub-cycle)
  if (utils::strmatch(update->integrate_style, "^respa")) {
    ilevel_respa = dynamic_cast<Respa *>(update->integrate)->nlevels - 1;
    if (respa_level >= 0) ilevel_respa = MIN(respa_level, ilevel_respa);
  }
}

/* ----------------------------------------------------------------------
   no-fail zone: the loaded particles and every partner of their reference
   families, i.e. all particles within one horizon of the loaded layer.
   Marked once, when the families first exist (broken bonds count as
   members too), so that no later setup, rebalancing or restart moves it.
------------------------------------------------------------------------- */

void FixPeriShaleLoad::mark_zone(FixPeriShaleBonds *bonds)
{
  if (!nofail_flag || zone_marked || !bonds->built()) return;
  const int *mask = atom->mask;
  const int *npartner = bonds->npartner_of();
  const int nlocal = atom->nlocal;
  const tagint maxtag = atom->map_tag_max;
  bigint nmarked = 0, all = 0;
  for (int i = 0; i < nlocal; i++) {
    bool mark = (mask[i] & groupbit) != 0;
    for (int k = 0; k < npartner[i] && !mark; k++) {
      tagint t = bonds->partner_tag(i, k);
      if (t == FixPeriShaleBonds::LOST_PARTNER) continue;
      if (t < 0) t = -t;
      if (t > maxtag) continue;
      const int j = atom->map(t);
      if (j >= 0 && (mask[j] & groupbit)) mark = true;
    }
    zone[i] = mark ? 1 : 0;
    if (mark) nmarked++;
  }
  zone_marked = 1;
  MPI_Allreduce(&nmarked, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp, "PERI_SHALE load {}: no-fail zone of {} particles (fixed from now on)\n",
                   id, all);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleLoad::setup(int vflag)
{
  have_prev = 0;
  members_ncalls = -1;
  if (utils::strmatch(update->integrate_style, "^respa")) {
    auto *respa = dynamic_cast<Respa *>(update->integrate);
    respa->copy_flevel_f(ilevel_respa);
    apply(vflag, false);
    respa->copy_f_flevel(ilevel_respa);
  } else {
    apply(vflag, false);
  }
  check_boundary_layer();
}

void FixPeriShaleLoad::post_force_respa(int vflag, int ilevel, int /*iloop*/)
{
  if (ilevel == ilevel_respa) apply(vflag, true);
}

void FixPeriShaleLoad::min_setup(int vflag)
{
  // a minimizer moves the particles downhill in the potential energy: the
  // load's force without its energy (-sum b.x) pushes them on for ever
  if (!thermo_energy)
    error->all(FLERR,
               "Fix {} {} under minimize needs 'fix_modify {} energy yes': the minimizer must "
               "see the load's potential energy, or the loaded layer is pushed on without end",
               style, id, id);
  members_ncalls = -1;
  apply(vflag, false);
}

void FixPeriShaleLoad::post_force(int vflag)
{
  apply(vflag, true);
}

void FixPeriShaleLoad::min_post_force(int vflag)
{
  apply(vflag, false);
}

/* ----------------------------------------------------------------------
   the load's clock (start, ramp)
------------------------------------------------------------------------- */

double FixPeriShaleLoad::clock()
{
  // LAMMPS's time is its time at the start of the last run (atime) plus the
  // steps since: a straight run and the same run cut into pieces (or
  // continued from a restart file) sum the same steps in different pieces,
  // and the times differ in the last bits. The load keeps its own anchor
  // instead, moved only when the time step changes, the step goes back, or
  // the time is reset (reset_timestep ... time)
  const bigint n = update->ntimestep;
  const double lammps_time = update->atime + (n - update->atimestep) * update->dt;
  const double mine = clock_t0 + (n - clock_s0) * clock_dt;
  if (!clock_set || update->dt != clock_dt || n < clock_s0 ||
      std::fabs(mine - lammps_time) > 1.0e-9 * MAX(std::fabs(lammps_time), update->dt)) {
    clock_set = 1;
    clock_t0 = lammps_time;
    clock_s0 = n;
    clock_dt = update->dt;
    return lammps_time;
  }
  return mine;
}

/* ----------------------------------------------------------------------
   0 before t0, linear over the ramp, then 1
------------------------------------------------------------------------- */

double FixPeriShaleLoad::time_factor(double t) const
{
  if (t < t0) return 0.0;
  if (tramp > 0.0 && t < t0 + tramp) return (t - t0) / tramp;
  return 1.0;
}

void FixPeriShaleLoad::current_traction(double *t)
{
  if (tvar[0] >= 0 || tvar[1] >= 0 || tvar[2] >= 0) modify->clearstep_compute();
  double v[3];
  for (int d = 0; d < 3; d++)
    v[d] = (tvar[d] >= 0) ? input->variable->compute_equal(tvar[d]) : tvalue[d];
  if (tvar[0] >= 0 || tvar[1] >= 0 || tvar[2] >= 0) modify->addstep_compute(update->ntimestep + 1);
  if (pressure_flag) {
    // pressure pushes into the body: traction = -P n_out
    t[0] = t[1] = t[2] = 0.0;
    const int dir = face / 2;
    const double sign = (face % 2 == 0) ? 1.0 : -1.0;    // lo face: n_out = -e
    t[dir] = sign * v[0];
  } else {
    for (int d = 0; d < 3; d++) t[d] = v[d];
  }
}

/* ----------------------------------------------------------------------
   add the body force density; tally total force, energy, virial, work
------------------------------------------------------------------------- */

const std::vector<int> &FixPeriShaleLoad::group_members()
{
  const int nlocal = atom->nlocal;
  if (members_ncalls == neighbor->ncalls && members_nlocal == nlocal && !group->dynamic[igroup])
    return members;
  members_ncalls = neighbor->ncalls;
  members_nlocal = nlocal;
  members.clear();
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) members.push_back(i);
  return members;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleLoad::apply(int vflag, bool accumulate_work)
{
  const double time = clock();
  double t[3];
  current_traction(t);
  const double g = time_factor(time);
  for (int d = 0; d < 3; d++) bnow[d] = g * t[d] / layer_used;

  v_init(vflag);
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const imageint *image = atom->image;
  const double *vfrac = atom->vfrac;
  const double inv_h = pair->inv_thickness();
  const double dt = update->dt;

  double local[5] = {0.0, 0.0, 0.0, 0.0, 0.0};    // Fx Fy Fz energy work
  double unwrap[3];
  for (const int i : group_members()) {
    const double a = vfrac[i] * inv_h;    // physical measure (per thickness in 2d)
    f[i][0] += bnow[0];
    f[i][1] += bnow[1];
    f[i][2] += bnow[2];
    local[0] += bnow[0] * a;
    local[1] += bnow[1] * a;
    local[2] += bnow[2] * a;
    domain->unmap(x[i], image[i], unwrap);
    // energy in the density convention of pe (see pair peri/shale)
    local[3] -= bnow[0] * unwrap[0] + bnow[1] * unwrap[1] + bnow[2] * unwrap[2];
    if (accumulate_work && have_prev) {
      // v is the half-step velocity here: the step's displacement is dt v;
      // the force over the step is the mean of its two ends
      local[4] += 0.5 * a * dt *
          ((bprev[0] + bnow[0]) * v[i][0] + (bprev[1] + bnow[1]) * v[i][1] +
           (bprev[2] + bnow[2]) * v[i][2]);
    }
    if (evflag) {
      double vv[6];
      vv[0] = bnow[0] * a * unwrap[0];
      vv[1] = bnow[1] * a * unwrap[1];
      vv[2] = bnow[2] * a * unwrap[2];
      vv[3] = bnow[0] * a * unwrap[1];
      vv[4] = bnow[0] * a * unwrap[2];
      vv[5] = bnow[1] * a * unwrap[2];
      v_tally(i, vv);
    }
  }
  double all[5];
  MPI_Allreduce(local, all, 5, MPI_DOUBLE, MPI_SUM, world);
  for (int d = 0; d < 4; d++) ftotal[d] = all[d];
  work += all[4];
  for (int d = 0; d < 3; d++) bprev[d] = bnow[d];
  have_prev = 1;
}

/* ----------------------------------------------------------------------
   the group should be a boundary layer: within `layer` of a box face
------------------------------------------------------------------------- */

void FixPeriShaleLoad::check_boundary_layer()
{
  double **x0 = atom->x0;
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double tol = layer_used * (1.0 + 1e-6);
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  int far = 0, count = 0;
  // the extent of all atoms: shrink-wrapped boxes are this plus a margin
  double ext[6] = {HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL}, all[6];
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < 3; d++) {
      ext[2 * d] = MIN(ext[2 * d], x0[i][d]);
      ext[2 * d + 1] = MAX(ext[2 * d + 1], x0[i][d]);
    }
  for (int d = 0; d < 3; d++) { ext[2 * d] = -ext[2 * d]; }
  MPI_Allreduce(ext, all, 6, MPI_DOUBLE, MPI_MAX, world);
  for (int d = 0; d < 3; d++) all[2 * d] = -all[2 * d];
  const int dim = domain->dimension;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    count++;
    bool near = false;
    for (int d = 0; d < dim; d++) {
      const double dlo = MIN(x0[i][d] - lo[d], x0[i][d] - all[2 * d]);
      const double dhi = MIN(hi[d] - x0[i][d], all[2 * d + 1] - x0[i][d]);
      if (face >= 0 && face / 2 != d) continue;
      if (face < 0 || face % 2 == 0) near = near || fabs(dlo) <= tol;
      if (face < 0 || face % 2 == 1) near = near || fabs(dhi) <= tol;
    }
    if (!near) far++;
  }
  int allfar = 0, allcount = 0;
  MPI_Allreduce(&far, &allfar, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&count, &allcount, 1, MPI_INT, MPI_SUM, world);
  if (comm->me == 0) {
    if (allcount == 0)
      error->warning(FLERR, "Fix {} {}: group {} is empty", style, id, group->names[igroup]);
    else if (allfar)
      error->warning(FLERR,
                     "Fix {} {}: {} of {} particles of group {} are farther than the layer "
                     "thickness {:.6g} m from {}; the load is meant for a boundary layer",
                     style, id, allfar, allcount, group->names[igroup], layer_used,
                     face >= 0 ? FACES[face] : "any face of the body");
    utils::logmesg(lmp,
                   "PERI_SHALE load {}: {} particles, layer {:.6g} m, total force now "
                   "{:.6g} {:.6g} {:.6g} N{}{}\n",
                   id, allcount, layer_used, ftotal[0], ftotal[1], ftotal[2],
                   domain->dimension == 2 ? "/m" : "",
                   nofail_flag ? ", no-fail zone within one horizon" : "");
  }
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleLoad::compute_scalar()
{
  return ftotal[3];
}

/* ----------------------------------------------------------------------
   1-3: total applied force (N; N/m in 2d), 4: work done (J; J/m in 2d)
------------------------------------------------------------------------- */

double FixPeriShaleLoad::compute_vector(int n)
{
  if (n < 3) return ftotal[n];
  return work;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleLoad::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  // one tagged record (peri_shale_record.h); layouts 1 and 2 (lists of
  // numbers, layout 2 after a NaN) read too
  PeriShale::Record r;
  r.put("work", work);
  r.put("previous_traction", {bprev[0], bprev[1], bprev[2]});
  r.put("have_previous", have_prev);
  r.put("zone_marked", zone_marked);
  r.put("layer", layer_used);
  r.put("clock",
        {static_cast<double>(clock_set), clock_t0, static_cast<double>(clock_s0), clock_dt});
  const std::vector<char> bytes = r.bytes();
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixPeriShaleLoad::restart(char *buf)
{
  if (PeriShale::Record::starts_record(buf, 8)) {
    PeriShale::Record r;
    try {
      r = PeriShale::Record::parse(buf);
    } catch (std::exception &e) {
      error->all(FLERR, "Fix {} {}: corrupt restart data: {}", style, id, e.what());
    }
    work = r.value("work", 0.0);
    // the zone itself comes with the atoms (per-atom restart data)
    zone_marked = nofail_flag ? static_cast<int>(r.value("zone_marked", 0.0)) : 0;
    layer_used = r.value("layer", 0.0);
    const auto &clock = r.values("clock");
    if (clock.size() == 4) {
      clock_set = static_cast<int>(clock[0]);
      clock_t0 = clock[1];
      clock_s0 = static_cast<bigint>(clock[2]);
      clock_dt = clock[3];
    }
    return;
  }
  auto *list = (double *) buf;
  const int layout2 = std::isnan(list[0]);
  if (layout2) list++;
  work = list[0];
  zone_marked = nofail_flag ? static_cast<int>(list[5]) : 0;
  layer_used = list[6];
  if (layout2) {
    clock_set = static_cast<int>(list[7]);
    clock_t0 = list[8];
    clock_s0 = static_cast<bigint>(list[9]);
    clock_dt = list[10];
  }
}

/* ----------------------------------------------------------------------
   per-atom zone flags
------------------------------------------------------------------------- */

void FixPeriShaleLoad::grow_arrays(int nmax)
{
  memory->grow(zone, nmax, "peri/shale/load:zone");
}

void FixPeriShaleLoad::copy_arrays(int i, int j, int)
{
  zone[j] = zone[i];
}

void FixPeriShaleLoad::set_arrays(int i)
{
  zone[i] = 0;
}

int FixPeriShaleLoad::pack_exchange(int i, double *buf)
{
  buf[0] = zone[i];
  return 1;
}

int FixPeriShaleLoad::unpack_exchange(int nlocal, double *buf)
{
  zone[nlocal] = static_cast<int>(buf[0]);
  return 1;
}

int FixPeriShaleLoad::pack_restart(int i, double *buf)
{
  buf[0] = 2;
  buf[1] = zone[i];
  return 2;
}

void FixPeriShaleLoad::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  zone[nlocal] = static_cast<int>(extra[nlocal][m + 1]);
}

double FixPeriShaleLoad::memory_usage()
{
  return nofail_flag ? atom->nmax * sizeof(int) : 0.0;
}

/* ----------------------------------------------------------------------
   after a run: warn when the loaded layer has come off the body (most of
   the bonds of its particles broken), once per new state
------------------------------------------------------------------------- */

void FixPeriShaleLoad::post_run()
{
  auto fixes = modify->get_fix_by_style(FixPeriShaleBonds::ID);
  auto *bonds = fixes.empty() ? nullptr : dynamic_cast<FixPeriShaleBonds *>(fixes.front());
  if (!bonds || !bonds->built()) return;
  const int *mask = atom->mask;
  const int *npartner = bonds->npartner_of();
  const int *nbroken = bonds->nbroken_of();
  bigint local[2] = {0, 0}, all[2] = {0, 0};
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit) {
      local[0] += npartner[i];
      local[1] += nbroken[i];
    }
  MPI_Allreduce(local, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] > 0 && 2 * all[1] > all[0] && all[1] > detach_warned) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix {} {}: {} of the {} bond ends of the loaded particles are broken: "
                     "the loaded layer has come off the body{}",
                     style, id, all[1], all[0],
                     nofail_flag ? "" : " (nofail yes keeps the bonds near the load intact)");
    detach_warned = all[1];
  }
}
