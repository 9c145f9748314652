/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Adaptive dynamic relaxation (see fix_peri_shale_adr.h, peri_shale_adr.h).
------------------------------------------------------------------------- */

#include "fix_peri_shale_adr.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_adr.h"
#include "peri_shale_mpi_sums.h"
#include "peri_shale_record.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPeriShaleADR::FixPeriShaleADR(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), safety(2.0)
{
  if (!atom->peri_flag || !atom->rmass || !atom->x0)
    error->all(FLERR, "Fix {} requires atom style peri", style);
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, std::string("fix ") + style, error);
    if (strcmp(arg[iarg], "safety") == 0) {
      safety = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(safety >= 1.0))
        error->all(FLERR, "Fix {} safety must be >= 1 (a stable step needs it), got {}", style,
                   arg[iarg + 1]);
    } else {
      error->all(FLERR, "Fix {}: unknown keyword {} (expected safety)", style, arg[iarg]);
    }
  }
  time_integrate = 1;
  scalar_flag = vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extscalar = extvector = 0;
  restart_global = 1;
  restart_peratom = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) aprev[i][0] = aprev[i][1] = aprev[i][2] = 0.0;
}

FixPeriShaleADR::~FixPeriShaleADR()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(aprev);
}

int FixPeriShaleADR::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleADR::init()
{
  bonds = FixPeriShaleBonds::find(lmp, std::string("Fix ") + style);
  // (its damping reads the bond network's stiffness: the bond-based model's)
  const PairPeriShale *pair = PairPeriShale::find(lmp, std::string("Fix ") + style);
  if (pair->bond_model().state_based())
    error->all(FLERR,
               "Fix {} {}: adaptive dynamic relaxation takes the bond-based model; the "
               "materials have a Poisson ratio (nu), the state-based model (relax it with fix "
               "viscous or minimize instead)",
               style, id);
  dtv = update->dt;
  // a particle integrated twice (fix nve and this) would not relax: refuse
  for (auto *f : modify->get_fix_list()) {
    if (f == this || !f->time_integrate) continue;
    int mine = 0, all = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((atom->mask[i] & groupbit) && (atom->mask[i] & group->bitmask[f->igroup])) mine = 1;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
    if (all)
      error->all(FLERR,
                 "Fix {} {} and fix {} {} both integrate particles of group {}: fix "
                 "peri/shale/adr replaces the time integration (unfix one of them)",
                 style, id, f->style, f->id, group->names[igroup]);
  }
}

/* ----------------------------------------------------------------------
   the reference stable time step (the bonds', kept for the simulation):
   the fictitious density makes the run's dt stable with the safety margin
------------------------------------------------------------------------- */

void FixPeriShaleADR::setup(int)
{
  dtv = update->dt;
  dtref = bonds->silling_askari_timestep();
  if (!(dtref > 0.0))
    error->all(FLERR, "Fix {}: the bonds have no stable time step (no particle has bonds)", style);
  residual();
}

double FixPeriShaleADR::lambda(int i) const
{
  return PeriShale::adr_density(atom->rmass[i], dtv, dtref, safety);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleADR::initial_integrate(int)
{
  double **x = atom->x, **v = atom->v;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (mask[i] & groupbit)
      for (int d = 0; d < 3; d++) x[i][d] += dtv * v[i][d];
}

/* ----------------------------------------------------------------------
   the damping from Rayleigh's quotient of the local diagonal stiffness
   (summed the same bits on any number of ranks), then the half-step
   velocities; the first step of a simulation has no quotient (c = 0)
------------------------------------------------------------------------- */

void FixPeriShaleADR::final_integrate()
{
  double **x = atom->x, **v = atom->v, **f = atom->f, **x0 = atom->x0;
  const int *mask = atom->mask;
  const imageint *image = atom->image;
  const int nlocal = atom->nlocal;
  std::vector<std::array<double, 2>> terms;
  terms.reserve(nlocal);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double xu[3];
    domain->unmap(x[i], image[i], xu);
    const double lam = lambda(i);
    std::array<double, 2> t = {0.0, 0.0};
    for (int d = 0; d < 3; d++) {
      const double u = xu[d] - x0[i][d];
      if (have_before)
        t[0] += PeriShale::adr_quotient_term(u, f[i][d] / lam, aprev[i][d], dtv, v[i][d]);
      t[1] += u * u;
    }
    terms.push_back(t);
  }
  const auto sums = PeriShale::reproducible_sums<2>(terms, world);
  damping = have_before ? PeriShale::adr_damping(sums[0], sums[1], dtv) : 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double lam = lambda(i);
    for (int d = 0; d < 3; d++) {
      const double a = f[i][d] / lam;
      // (the first step: v = dt a / 2, Kilic and Madenci's start)
      v[i][d] = have_before ? PeriShale::adr_velocity(v[i][d], a, damping, dtv) : 0.5 * dtv * a;
      aprev[i][d] = a;
    }
  }
  have_before = 1;
  residual();
}

/* ----------------------------------------------------------------------
   the group's root-mean-square and largest force density (N/m^3): how far
   from equilibrium (the same bits on any number of ranks)
------------------------------------------------------------------------- */

void FixPeriShaleADR::residual()
{
  double **f = atom->f;
  const int *mask = atom->mask;
  std::vector<std::array<double, 2>> terms;
  double mx = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double f2 = f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2];
    terms.push_back({f2, 1.0});
    mx = std::max(mx, std::sqrt(f2));
  }
  const auto sums = PeriShale::reproducible_sums<2>(terms, world);
  rms = sums[1] > 0.0 ? std::sqrt(sums[0] / sums[1]) : 0.0;
  MPI_Allreduce(&mx, &fmax, 1, MPI_DOUBLE, MPI_MAX, world);
}

double FixPeriShaleADR::compute_scalar()
{
  return rms;
}

double FixPeriShaleADR::compute_vector(int n)
{
  if (n == 0) return damping;
  if (n == 1) return rms;
  return fmax;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleADR::grow_arrays(int nmax)
{
  memory->grow(aprev, nmax, 3, "peri/shale/adr:aprev");
}

void FixPeriShaleADR::copy_arrays(int i, int j, int)
{
  for (int d = 0; d < 3; d++) aprev[j][d] = aprev[i][d];
}

int FixPeriShaleADR::pack_exchange(int i, double *buf)
{
  for (int d = 0; d < 3; d++) buf[d] = aprev[i][d];
  return 3;
}

int FixPeriShaleADR::unpack_exchange(int nlocal, double *buf)
{
  for (int d = 0; d < 3; d++) aprev[nlocal][d] = buf[d];
  return 3;
}

/* ----------------------------------------------------------------------
   restart: the last step's accelerations per atom, and whether there was
   one and its damping (a tagged record)
------------------------------------------------------------------------- */

void FixPeriShaleADR::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  PeriShale::Record r;
  r.put("have_before", have_before);
  r.put("damping", damping);
  const std::vector<char> b = r.bytes();
  int size = static_cast<int>(b.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(b.data(), 1, b.size(), fp);
}

void FixPeriShaleADR::restart(char *buf)
{
  try {
    const PeriShale::Record r = PeriShale::Record::parse(buf);
    have_before = static_cast<int>(r.value("have_before", 0.0));
    damping = r.value("damping", 0.0);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix {}: cannot read the restart file's state ({})", style, e.what());
  }
}

int FixPeriShaleADR::pack_restart(int i, double *buf)
{
  buf[0] = 4;
  for (int d = 0; d < 3; d++) buf[1 + d] = aprev[i][d];
  return 4;
}

void FixPeriShaleADR::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  for (int d = 0; d < 3; d++) aprev[nlocal][d] = extra[nlocal][m + 1 + d];
}

double FixPeriShaleADR::memory_usage()
{
  return static_cast<double>(atom->nmax) * 3 * sizeof(double);
}
