/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   fix ID group peri/shale/fluid x y z pressure P|v_name [radius r]
   fix ID group peri/shale/fluid x y z rate Q|v_name [radius r]
------------------------------------------------------------------------- */

#include "fix_peri_shale_fluid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_fluid.h"
#include "peri_shale_mpi_sums.h"
#include "peri_shale_numerics.h"
#include "peri_shale_record.h"
#include "update.h"
#include "variable.h"

#include <array>
#include <cmath>
#include <cstring>
#include <exception>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int NSUM = 5;
using Terms = std::array<double, NSUM>;
// (the same bits on any number of ranks: peri_shale_mpi_sums.h)
Terms reproducible_sums(const std::vector<Terms> &terms, MPI_Comm world)
{
  return PeriShale::reproducible_sums<NSUM>(terms, world);
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixPeriShaleFluid::FixPeriShaleFluid(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), mode(PRESSURE), radius(0.0), value(0.0)
{
  if (narg < 8) utils::missing_cmd_args(FLERR, "fix peri/shale/fluid", error);
  if (!atom->peri_flag || !atom->vfrac || !atom->x0)
    error->all(FLERR, "Fix {} requires atom style peri", style);
  for (int d = 0; d < 3; d++) xinj[d] = utils::numeric(FLERR, arg[3 + d], false, lmp);
  if (domain->dimension == 2) xinj[2] = 0.0;
  for (int d = 0; d < domain->dimension; d++)
    if (xinj[d] < domain->boxlo[d] || xinj[d] > domain->boxhi[d])
      error->all(FLERR,
                 "Fix {}: the injection point ({}, {}, {}) lies outside the box ({} to {} along "
                 "{})",
                 style, xinj[0], xinj[1], xinj[2], domain->boxlo[d], domain->boxhi[d], "xyz"[d]);
  const std::string control = arg[6];
  if (control == "pressure")
    mode = PRESSURE;
  else if (control == "rate")
    mode = RATE;
  else
    error->all(FLERR, "Fix {}: expected pressure or rate after the injection point, got {}", style,
               control);
  if (utils::strmatch(arg[7], "^v_")) {
    varname = arg[7] + 2;
  } else {
    value = utils::numeric(FLERR, arg[7], false, lmp);
    if (value < 0.0)
      error->all(FLERR, "Fix {} {} must be >= 0 ({}), got {}", style, control,
                 mode == PRESSURE ? "Pa" : "m^3/s, m^2/s in 2d", arg[7]);
  }
  int iarg = 8;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "radius") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix peri/shale/fluid radius", error);
      radius = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(radius > 0.0))
        error->all(FLERR, "Fix {} radius must be > 0 (m), got {}", style, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix {} keyword {} (expected radius)", style, arg[iarg]);
    }
  }

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = 6;
  global_freq = 1;
  extscalar = 0;
  extvector = 0;
  energy_global_flag = 1;
  restart_global = 1;
  dynamic_group_allow = 0;
  comm_forward = 2;
  maxexchange = 1;
  create_attribute = 1;
  FixPeriShaleFluid::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
}

FixPeriShaleFluid::~FixPeriShaleFluid()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(wet);
  memory->destroy(ssum);
}

int FixPeriShaleFluid::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleFluid::init()
{
  auto *pair = PairPeriShale::find(lmp, fmt::format("Fix {}", style));
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Fix {}", style));
  horizon = pair->horizon();
  inv_h = pair->inv_thickness();
  reach = (radius > 0.0) ? radius : horizon;
  if (!varname.empty()) {
    ivar = input->variable->find(varname.c_str());
    if (ivar < 0) error->all(FLERR, "Fix {}: variable {} does not exist", style, varname);
    if (!input->variable->equalstyle(ivar))
      error->all(FLERR, "Fix {}: variable {} is not equal-style", style, varname);
  }
  if (mode == RATE) {
    if (update->whichflag == 2)
      error->all(FLERR,
                 "Fix {} rate: the injected volume needs time; minimize with 'pressure' instead",
                 style);
    if (!utils::strmatch(update->integrate_style, "^verlet"))
      error->all(FLERR, "Fix {} rate requires run_style verlet", style);
    // the pressure is found from the step's other forces: fixes that add
    // forces after this one are not in it
    bool after = false;
    for (auto *f : modify->get_fix_list()) {
      if (f == this) {
        after = true;
        continue;
      }
      if (after && (f->setmask() & POST_FORCE) && comm->me == 0)
        error->warning(FLERR,
                       "Fix {} rate: fix {} adds forces after it; define it before fix {} so "
                       "that the injected volume is met",
                       style, f->id, id);
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleFluid::setup(int)
{
  apply(true, true);
}

void FixPeriShaleFluid::min_setup(int)
{
  if (!thermo_energy)
    error->all(FLERR,
               "Fix {} {} under minimize needs 'fix_modify {} energy yes': the minimizer must "
               "see the pressure's potential energy -p V",
               style, id, id);
  apply(false, true);
}

void FixPeriShaleFluid::post_force(int)
{
  apply(true, false);
}

void FixPeriShaleFluid::min_post_force(int)
{
  apply(false, false);
}

/* ----------------------------------------------------------------------
   the pressure control's value now (Pa or m^3/s)
------------------------------------------------------------------------- */

double FixPeriShaleFluid::current_value()
{
  if (ivar < 0) return value;
  modify->clearstep_compute();
  const double v = input->variable->compute_equal(ivar);
  modify->addstep_compute(update->ntimestep + 1);
  if (!(v >= 0.0))
    error->all(FLERR, "Fix {}: variable {} gives a {} of {} at step {}; it must be >= 0", style,
               varname, mode == PRESSURE ? "pressure" : "rate", v, update->ntimestep);
  return v;
}

/* ----------------------------------------------------------------------
   the partner of broken entry k of local particle i, as the image nearest
   to i (-1: intact, or no longer within reach)
------------------------------------------------------------------------- */

int FixPeriShaleFluid::broken_partner(int i, int k) const
{
  const int l = bonds->partner_index()[i][k];
  if (l >= 0) return -1;
  const tagint t = -static_cast<tagint>(l);
  if (t > atom->map_tag_max) return -1;
  const int j = atom->map(t);
  return (j < 0) ? -1 : domain->closest_image(i, j);
}

// |xi| of the bond i-j, from the reference positions (the bits of the
// bond fix's restored reference lengths)
double FixPeriShaleFluid::reference_distance(int i, int j) const
{
  double **x0 = atom->x0;
  double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
  bonds->reference_minimum_image(d);
  return PeriShale::bond_vector_length(d);
}

/* ----------------------------------------------------------------------
   S = sum_j a_j |xi| over the reference family of each local particle (a
   particle may get its first broken bond at any step), then to the ghosts;
   again after every re-neighboring (the ghosts change): one pass over the
   entries, a few per cent of a force evaluation
------------------------------------------------------------------------- */

void FixPeriShaleFluid::update_sums()
{
  if (bonds->refresh_count() == sums_refresh) return;
  sums_refresh = bonds->refresh_count();
  const int nlocal = atom->nlocal;
  const int *npartner = bonds->npartner_of();
  int *const *link = bonds->partner_index();
  const PeriShale::EntryConstants &cst = bonds->constants();
  const double *vfrac = atom->vfrac;
  for (int i = 0; i < nlocal; i++) {
    double s = 0.0;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = (link[i][k] >= 0) ? link[i][k] : broken_partner(i, k);
      if (j < 0) continue;    // (out of reach: a fragment far away)
      const double xk = cst.xi(i, k);
      const double xi = (link[i][k] >= 0 || !std::isnan(xk)) ? xk : reference_distance(i, j);
      s += vfrac[j] * inv_h * xi;
    }
    ssum[i] = s;
  }
  comm_sums = 1;
  comm->forward_comm(this);
  comm_sums = 0;
}

/* ----------------------------------------------------------------------
   the wet particles: those within the injection radius with a broken
   bond, and every particle a chain of broken bonds links to one of them
   (collective; repeated until no rank finds a new one)
------------------------------------------------------------------------- */

void FixPeriShaleFluid::update_wet()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *npartner = bonds->npartner_of();
  const int *nbroken = bonds->nbroken_of();
  double **x0 = atom->x0;
  const double reach2 = reach * reach;
  int changed = 0;
  for (int i = 0; i < nlocal; i++) {
    if (wet[i] || nbroken[i] == 0 || !(mask[i] & groupbit)) continue;
    double d[3] = {x0[i][0] - xinj[0], x0[i][1] - xinj[1], x0[i][2] - xinj[2]};
    bonds->reference_minimum_image(d);
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= reach2) {
      wet[i] = 1;
      changed = 1;
    }
  }
  // (each pass reads the ghosts' flags of the last communication; the
  // ghosts are up to date when no rank finds a new one)
  while (true) {
    for (int i = 0; i < nlocal; i++) {
      if (wet[i] || nbroken[i] == 0 || !(mask[i] & groupbit)) continue;
      for (int k = 0; k < npartner[i]; k++) {
        const int j = broken_partner(i, k);
        if (j >= 0 && wet[j]) {
          wet[i] = 1;
          changed = 1;
          break;
        }
      }
    }
    int any = 0;
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) break;
    comm->forward_comm(this);
    changed = 0;
  }
}

/* ----------------------------------------------------------------------
   the crack volume, the pressure and its forces (see peri_shale_fluid.h)
------------------------------------------------------------------------- */

void FixPeriShaleFluid::apply(bool dynamics, bool at_setup)
{
  if (!bonds->built()) error->all(FLERR, "Fix {}: the bond families do not exist yet", style);
  if (at_setup) {
    // from the bonds alone: the same set as the run that wrote a restart
    // file or ran the steps before
    for (int i = 0; i < atom->nlocal + atom->nghost; i++) wet[i] = 0;
    double vlocal = 0.0;
    for (int i = 0; i < atom->nlocal; i++) vlocal += atom->vfrac[i] * inv_h;
    MPI_Allreduce(&vlocal, &vbody, 1, MPI_DOUBLE, MPI_SUM, world);
  }
  // (S and the wet flags of the ghosts again after every re-neighboring)
  update_sums();
  update_wet();

  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const int *npartner = bonds->npartner_of();
  const int *nbroken = bonds->nbroken_of();
  const double *vfrac = atom->vfrac;
  const double *rho = atom->rmass;
  double **x = atom->x, **v = atom->v, **f = atom->f;
  const double dt = update->dt;
  // a step's displacement without the pressure is dt v + c dt^2 f / rho
  // (velocity Verlet: v is the half-step velocity here, the whole step's
  // at a run's setup)
  const double cf = (at_setup ? 0.5 : 1.0) * dt * dt * force->ftm2v;
  const double area_factor = PeriShale::fluid_area_factor(dim, horizon);

  // (per wet particle: its index and the force density per unit pressure)
  const PeriShale::EntryConstants &cst = bonds->constants();
  std::vector<int> rows;
  std::vector<double> g;
  std::vector<Terms> terms;
  bigint nw = 0;
  for (int i = 0; i < nlocal; i++) {
    if (!wet[i] || nbroken[i] == 0) continue;
    nw++;
    const double ai = vfrac[i] * inv_h;
    Terms t = {0.0, 0.0, 0.0, 0.0, 0.0};    // volume, area, energy, drift, response
    double gi[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < npartner[i]; k++) {
      const int j = broken_partner(i, k);
      if (j < 0 || !wet[j]) continue;
      const double d[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double r = PeriShale::bond_vector_length(d);
      if (!(r > 0.0)) continue;
      // (a broken entry keeps its reference length unless its row was
      // received or read since: then NaN, and the same bits from x0)
      const double xk = cst.xi(i, k);
      const double xi = std::isnan(xk) ? reference_distance(i, j) : xk;
      const double aj = vfrac[j] * inv_h;
      const double beta = PeriShale::fluid_bond_weight(dim, ssum[i], ssum[j]);
      // (each bond from both of its ends: half from each)
      t[0] += 0.5 * beta * ai * aj * (r - xi);
      t[1] += 0.5 * beta * ai * aj * xi * area_factor;
      t[2] += 0.25 * beta * (ai + aj) * (r - xi);
      for (int c = 0; c < dim; c++) gi[c] += beta * aj * d[c] / r;
    }
    rows.push_back(i);
    g.insert(g.end(), gi, gi + 3);
    for (int c = 0; c < dim; c++) {
      if (dynamics) {
        const double step = dt * v[i][c] + cf * f[i][c] / rho[i];
        t[3] += ai * gi[c] * step;
        t[4] += cf * ai * gi[c] * gi[c] / rho[i];
      }
    }
    terms.push_back(t);
  }
  const Terms all = reproducible_sums(terms, world);
  bigint nwall = 0;
  MPI_Allreduce(&nw, &nwall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  volume = all[0];
  area = all[1];
  nwet = nwall;
  if (nwet == 0)
    error->all(FLERR,
               "Fix {}: no broken bond within {} m of the injection point ({}, {}, {}): the fluid "
               "needs a crack to enter (a fix peri/shale/crack ... bonds broken through the "
               "point, defined before the first run)",
               style, reach, xinj[0], xinj[1], xinj[2]);

  // the pressure: a split run or a restart continues with the pressure the
  // step already had (the velocities at a setup are a whole step's)
  const bool continues = at_setup && state_step == update->ntimestep;
  if (mode == PRESSURE) {
    pressure = current_value();
  } else if (!continues) {
    const double q = current_value();
    // the fluid first fills the crack as it is (its volume then, negative
    // where the in-situ stress closes a notch); the injected volume adds to it
    if (!started) {
      started = 1;
      volume0 = volume;
    }
    if (!at_setup) injected = target;
    target = injected + q * dt;
    pressure = PeriShale::fluid_volume_pressure(volume0 + target, volume, all[3], all[4]);
    if (target > vbody)
      error->all(FLERR,
                 "Fix {}: the injected volume {} m^{} is more than the body's volume {} m^{}; "
                 "the rate is too high for this body",
                 style, target, dim, vbody, dim);
  }
  if (dynamics && !at_setup) {
    if (have_prev) work += 0.5 * (pressure_prev + pressure) * (volume - volume_prev);
    have_prev = 1;
  } else if (dynamics && !continues) {
    have_prev = 1;
  }
  pressure_prev = pressure;
  volume_prev = volume;
  state_step = update->ntimestep;
  energy = -pressure * all[2];
  if (at_setup && comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE fluid {}: {} wet particles, crack volume {:.6g} m^{}, wetted {} "
                   "{:.6g} m{}, pressure {:.6g} Pa ({})\n",
                   id, nwet, volume, dim, dim == 2 ? "length" : "area", area, dim == 2 ? "" : "^2",
                   pressure, mode == PRESSURE ? "pressure control" : "rate control");

  for (std::size_t w = 0; w < rows.size(); w++)
    for (int c = 0; c < dim; c++) f[rows[w]][c] += pressure * g[3 * w + c];
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleFluid::compute_scalar()
{
  return energy;
}

// 1 pressure (Pa), 2 crack volume (m^3; m^2 in 2d), 3 wetted crack area
// (m^2; a length in 2d), 4 injected volume (with rate: since the start of
// the injection, which added it to the crack's volume then), 5 work done
// (J; J/m in 2d),
// 6 wet particles
double FixPeriShaleFluid::compute_vector(int n)
{
  switch (n) {
    case 0:
      return pressure;
    case 1:
      return volume;
    case 2:
      return area;
    case 3:
      return (mode == RATE) ? injected : volume;
    case 4:
      return work;
    default:
      return static_cast<double>(nwet);
  }
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleFluid::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  PeriShale::Record r;
  r.put("pressure", pressure);
  r.put("injected", {injected, target});
  r.put("initial_volume", {static_cast<double>(started), volume0});
  r.put("previous", {pressure_prev, volume_prev, static_cast<double>(have_prev)});
  r.put("work", work);
  r.put("step", static_cast<double>(state_step));
  const std::vector<char> bytes = r.bytes();
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixPeriShaleFluid::restart(char *buf)
{
  PeriShale::Record r;
  try {
    r = PeriShale::Record::parse(buf);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix {} {}: corrupt restart data: {}", style, id, e.what());
  }
  pressure = r.value("pressure", 0.0);
  const auto &inj = r.values("injected");
  if (inj.size() == 2) {
    injected = inj[0];
    target = inj[1];
  }
  const auto &v0 = r.values("initial_volume");
  if (v0.size() == 2) {
    started = static_cast<int>(v0[0]);
    volume0 = v0[1];
  }
  const auto &prev = r.values("previous");
  if (prev.size() == 3) {
    pressure_prev = prev[0];
    volume_prev = prev[1];
    have_prev = static_cast<int>(prev[2]);
  }
  work = r.value("work", 0.0);
  state_step = static_cast<bigint>(r.value("step", -1.0));
}

/* ----------------------------------------------------------------------
   per atom: the wet flag travels with the atom; S is computed again
------------------------------------------------------------------------- */

void FixPeriShaleFluid::grow_arrays(int n)
{
  memory->grow(wet, n, "peri/shale/fluid:wet");
  memory->grow(ssum, n, "peri/shale/fluid:ssum");
  for (int i = nmax; i < n; i++) {
    wet[i] = 0;
    ssum[i] = 0.0;
  }
  nmax = std::max(nmax, n);
  sums_refresh = -1;
}

void FixPeriShaleFluid::copy_arrays(int i, int j, int)
{
  wet[j] = wet[i];
  ssum[j] = ssum[i];
}

void FixPeriShaleFluid::set_arrays(int i)
{
  wet[i] = 0;
  ssum[i] = 0.0;
}

int FixPeriShaleFluid::pack_exchange(int i, double *buf)
{
  buf[0] = wet[i];
  return 1;
}

int FixPeriShaleFluid::unpack_exchange(int nlocal, double *buf)
{
  wet[nlocal] = static_cast<int>(buf[0]);
  return 1;
}

int FixPeriShaleFluid::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    buf[m++] = wet[list[k]];
    if (comm_sums) buf[m++] = ssum[list[k]];
  }
  return m;
}

void FixPeriShaleFluid::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    wet[first + k] = static_cast<int>(buf[m++]);
    if (comm_sums) ssum[first + k] = buf[m++];
  }
}

double FixPeriShaleFluid::memory_usage()
{
  return static_cast<double>(nmax) * (sizeof(int) + sizeof(double));
}
