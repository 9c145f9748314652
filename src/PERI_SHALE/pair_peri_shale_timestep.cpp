/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The time-step policy of pair peri/shale (see pair_peri_shale_timestep.h).
------------------------------------------------------------------------- */

#include "pair_peri_shale_timestep.h"

#include "peri_shale_lps.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "fix_peri_shale_timestep.h"
#include "modify.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_numerics.h"
#include "peri_shale_physics.h"
#include "platform.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   pair_style keywords timestep_check, timestep_safety, timestep_estimate
------------------------------------------------------------------------- */

bool PairPeriShaleTimestep::keyword(const std::string &key, const std::string &val)
{
  if (key == "timestep_check") {
    if (val == "no")
      check = CHECK_NO;
    else if (val == "warn")
      check = CHECK_WARN;
    else if (val == "error")
      check = CHECK_ERROR;
    else
      error->all(FLERR, "Pair style peri/shale timestep_check must be no, warn or error, got {}",
                 val);
  } else if (key == "timestep_safety") {
    safety = utils::numeric(FLERR, val, false, lmp);
    if (!(safety > 0.0))
      error->all(FLERR, "Pair style peri/shale timestep_safety must be > 0, got {}", val);
  } else if (key == "timestep_estimate") {
    if (val == "silling")
      estimate = SILLING;
    else if (val == "directional")
      estimate = DIRECTIONAL;
    else if (val == "network")
      estimate = NETWORK;
    else
      error->all(FLERR,
                 "Pair style peri/shale timestep_estimate must be silling, directional or "
                 "network, got {}",
                 val);
  } else {
    return false;
  }
  return true;
}

/* ---------------------------------------------------------------------- */

void PairPeriShaleTimestep::run_setup(const Context &c)
{
  update_reference(c, c.bonds->built_at_this_setup());
  check_timestep(c);
}

/* ----------------------------------------------------------------------
   stable time step (Silling and Askari 2005) from the intact bonds, each
   particle's sum in the canonical order of its entries
------------------------------------------------------------------------- */

double PairPeriShaleTimestep::family_timestep(const Context &c, bool directional) const
{
  const FixPeriShaleBonds *bonds = c.bonds;
  const PeriShale::BondModel &bmodel = *c.model;
  double *const *gfac = bonds->bond_factor();    // anisotropic plies (else nullptr)
  const int *npartner = bonds->npartner_of();
  int *const *jlocal = bonds->partner_index();
  const PeriShale::EntryConstants &cst = bonds->constants();
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const double *rmass = atom->rmass;
  double **x = atom->x;
  const double inv_h = c.inv_thickness;
  // the state-based model: the bond part with the particle's own weighted
  // volume (the model's c0 has the continuum's) and the dilatation's part
  const double *wvol = bmodel.state_based() ? bonds->weighted_volume() : nullptr;
  const double m0 = PeriShale::lps_weighted_volume(domain->dimension, bmodel.horizon());
  const double dim = domain->dimension;
  double dtmin = HUGE_VAL;
  const int nthreads = comm->nthreads;
  (void) nthreads;
  // (each particle's estimate on its own; their smallest is the same on any
  // number of OpenMP threads)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && nlocal > 4096) schedule(static) \
    reduction(min                                                                                  \
              : dtmin)
#endif
  for (int i = 0; i < nlocal; i++) {
    double sum = 0.0, swx = 0.0, sbwx = 0.0;
    double t[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const double mscale = (wvol && wvol[i] > 0.0) ? m0 / wvol[i] : 1.0;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = jlocal[i][k];
      if (j < 0) continue;
      const double xi = cst.xi(i, k);
      // (a partner at the horizon's rounding counts zero)
      const double cxi = mscale *
          std::max(0.0, bmodel.micro_modulus(type[i], type[j], xi, gfac ? gfac[i][k] : 1.0));
      const double kb = vfrac[j] * inv_h * cxi / xi;
      if (wvol) {
        const double wxa = PeriShale::lps_influence(xi, bmodel.horizon()) * xi * vfrac[j] * inv_h;
        swx += wxa;
        sbwx +=
            wxa *
            std::max(
                std::fabs(PeriShale::lps_dilatation_coefficient(bmodel.lps_moduli_of(type[i]))),
                std::fabs(PeriShale::lps_dilatation_coefficient(bmodel.lps_moduli_of(type[j]))));
      }
      sum += kb;
      if (directional) {
        double e[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        if (!(r > 0.0)) continue;
        for (double &v : e) v /= r;
        t[0] += kb * e[0] * e[0];
        t[1] += kb * e[1] * e[1];
        t[2] += kb * e[2] * e[2];
        t[3] += kb * e[0] * e[1];
        t[4] += kb * e[0] * e[2];
        t[5] += kb * e[1] * e[2];
      }
    }
    if (wvol && wvol[i] > 0.0) {
      // the dilatation couples a particle to its partners' partners: by
      // Gershgorin's bound its row of the linearised equations adds at most
      // 4 d S sum_j |beta| w xi A_j / m^2 (S = sum_j w xi A_j), half of it
      // here as Silling and Askari's sum counts the bond part
      const double add = 2.0 * dim * swx * sbwx / (wvol[i] * wvol[i]);
      sum += add;
      for (int d = 0; d < 3; d++) t[d] += add;
    }
    if (!(sum > 0.0)) continue;
    const double dt = directional ? PeriShale::stable_time_step_directional(rmass[i], t)
                                  : PeriShale::stable_time_step(rmass[i], sum);
    dtmin = MIN(dtmin, dt);
  }
  double all = HUGE_VAL;
  MPI_Allreduce(&dtmin, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return all;
}

double PairPeriShaleTimestep::stable(const FixPeriShaleBonds *bonds) const
{
  if (!bonds) return 0.0;
  switch (estimate) {
    case DIRECTIONAL:
      return bonds->directional_timestep();
    case NETWORK:
      return bonds->network_limit_timestep();
    default:
      return bonds->silling_askari_timestep();
  }
}

/* ----------------------------------------------------------------------
   the stability limit of velocity Verlet on the bond network itself,
   2 / omega_max, with omega_max^2 the largest eigenvalue of the linearised
   equations of motion rho_i u_i'' = -sum_j K_ij e e^T (u_i - u_j) (K the
   kernel's entry stiffness, plus closed contacts with contact on; e the
   bond direction), from a Lanczos iteration
   in the mass inner product. The start vector is a hash of each particle's
   position, every matrix-vector product sums a particle's entries in the
   canonical order, and the inner products are fixed-point sums, so the
   estimate is bitwise the same on any number of ranks. The Lanczos value
   approaches omega_max^2 from below; it stops when an iteration changes it
   by less than 2e-5 (relative), some 40 iterations on a uniform lattice,
   where the limit is then overestimated by less than 0.1 %.
------------------------------------------------------------------------- */

double PairPeriShaleTimestep::network_timestep(const Context &c, int *iterations) const
{
  FixPeriShaleBonds *bonds = c.bonds;
  const PeriShale::BondModel &bmodel = *c.model;
  const int *npartner = bonds->npartner_of();
  int *const *jlocal = bonds->partner_index();
  const PeriShale::EntryConstants &cst = bonds->constants();
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const double *rmass = atom->rmass;
  double **x = atom->x;
  const double inv_h = c.inv_thickness;
  const int ndim = (domain->dimension == 2) ? 2 : 3;
  constexpr int MAXITER = 200;
  constexpr double TOL = 2.0e-5;

  bigint nall_global = 0, nlocal_big = nlocal;
  MPI_Allreduce(&nlocal_big, &nall_global, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const double nterms = static_cast<double>(nall_global);

  std::vector<double> mass(nlocal);
  for (int i = 0; i < nlocal; i++) mass[i] = rmass[i] * vfrac[i] * inv_h;
  // <a, b> in the mass inner product, as a fixed-point sum (order-free)
  auto dot = [&](const std::vector<double> &a, const std::vector<double> &b) {
    std::vector<double> t(nlocal);
    double tmax = 0.0, all = 0.0;
    for (int i = 0; i < nlocal; i++) {
      t[i] = mass[i] *
          (a[3 * i] * b[3 * i] + a[3 * i + 1] * b[3 * i + 1] + a[3 * i + 2] * b[3 * i + 2]);
      tmax = MAX(tmax, fabs(t[i]));
    }
    MPI_Allreduce(&tmax, &all, 1, MPI_DOUBLE, MPI_MAX, world);
    const int shift = PeriShale::fixed_point_shift(all, nterms);
    long long sum = 0, total = 0;
    for (int i = 0; i < nlocal; i++) sum += PeriShale::to_fixed_point(t[i], shift);
    MPI_Allreduce(&sum, &total, 1, MPI_LONG_LONG, MPI_SUM, world);
    return PeriShale::from_fixed_point(total, shift);
  };

  std::vector<double> lanczos(3 * static_cast<size_t>(nall), 0.0);
  std::vector<double> q(3 * nlocal, 0.0), qprev(3 * nlocal, 0.0), w(3 * nlocal, 0.0);
  for (int i = 0; i < nlocal; i++)
    for (int d = 0; d < ndim; d++) {
      unsigned long long key = 0x51ed270b27a3c1f5ULL * (d + 1);
      for (int k = 0; k < ndim; k++) {
        unsigned long long bits = 0;
        memcpy(&bits, &x[i][k], sizeof(bits));
        key = (key ^ bits) * 0x100000001b3ULL;
      }
      q[3 * i + d] = PeriShale::hash_uniform(key);
    }
  double norm = sqrt(dot(q, q));
  if (!(norm > 0.0)) return HUGE_VAL;
  for (double &v : q) v /= norm;

  // with contact on, every pair whose contact distance is 0.9 of its bond
  // length (the nearest and diagonal neighbours of a lattice) counts with
  // the larger of its bond's stiffness and the radial stiffness of a closed
  // contact (particles touch only once their bond is broken, so a pair has
  // one or the other: a bound for every state of the bonds)
  const double contact_xi = (c.contact_reach > 0.0) ? c.contact_reach / 0.9 : -1.0;
  const double delta = bmodel.horizon();
  std::vector<double> alpha, beta;
  double theta = 0.0;
  int it = 0;
  // the state-based model: its linearised force, from each particle's
  // linearised dilatation (its coefficients a = beta theta / m and b = d (d
  // + 2) mu / m, sent to the ghosts each iteration; the entries hold w A_j)
  const double *wvol = bmodel.state_based() ? bonds->weighted_volume() : nullptr;
  std::vector<double> coef(wvol ? 3 * static_cast<size_t>(nall) : 0, 0.0);
  auto extension = [&](int i, int j, const double *e, double r) {
    const double *qi = &lanczos[3 * i], *qj = &lanczos[3 * j];
    return ((qj[0] - qi[0]) * e[0] + (qj[1] - qi[1]) * e[1] + (qj[2] - qi[2]) * e[2]) / r;
  };
  for (it = 1; it <= MAXITER; it++) {
    // w = A q - beta q_prev, with A q from each particle's entries in order
    std::copy(q.begin(), q.end(), lanczos.begin());
    bonds->forward_comm_vector3(lanczos);
    if (wvol) {
      for (int i = 0; i < nlocal; i++) {
        double t = 0.0;
        for (int k = 0; k < npartner[i]; k++) {
          const int j = jlocal[i][k];
          if (j < 0) continue;
          const double e[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
          const double r = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
          if (r > 0.0) t += cst.k(i, k) * cst.xi(i, k) * extension(i, j, e, r);
        }
        const PeriShale::LpsModuli &km = bmodel.lps_moduli_of(type[i]);
        const double m = wvol[i];
        coef[3 * i] = (m > 0.0) ? PeriShale::lps_dilatation_coefficient(km) * (ndim * t / m) / m
                                : 0.0;
        coef[3 * i + 1] = (m > 0.0) ? ndim * (ndim + 2.0) * km.shear / m : 0.0;
      }
      bonds->forward_comm_vector3(coef);
    }
    for (int i = 0; i < nlocal; i++) {
      double acc[3] = {0.0, 0.0, 0.0};
      const double *qi = &lanczos[3 * i];
      for (int k = 0; k < npartner[i]; k++) {
        const int j = jlocal[i][k];
        if (j < 0) continue;
        double e[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
        const double rsq = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
        if (!(rsq > 0.0)) continue;
        const double *qj = &lanczos[3 * j];
        // (the state-based bond part's stiffness, (b_i + b_j) w A_j)
        const double xi = cst.xi(i, k), kik = cst.k(i, k);
        double kb = wvol ? (coef[3 * i + 1] + coef[3 * j + 1]) * kik : kik;
        if (xi <= contact_xi)
          kb = MAX(kb,
                   c.contact_scale * bmodel.peak_modulus(type[i], type[j]) / delta * vfrac[j] *
                       inv_h);
        double s =
            kb * ((qi[0] - qj[0]) * e[0] + (qi[1] - qj[1]) * e[1] + (qi[2] - qj[2]) * e[2]) / rsq;
        // (and its dilatation part along the bond)
        if (wvol) s -= (coef[3 * i] + coef[3 * j]) * xi * kik / sqrt(rsq);
        acc[0] += s * e[0];
        acc[1] += s * e[1];
        acc[2] += s * e[2];
      }
      const double b = beta.empty() ? 0.0 : beta.back();
      for (int d = 0; d < 3; d++) w[3 * i + d] = acc[d] / rmass[i] - b * qprev[3 * i + d];
    }
    const double a = dot(w, q);
    for (int n = 0; n < 3 * nlocal; n++) w[n] -= a * q[n];
    alpha.push_back(a);
    const double previous = theta;
    theta = PeriShale::tridiagonal_max_eigenvalue(alpha, beta);
    const double b = sqrt(MAX(dot(w, w), 0.0));
    if (it > 1 && theta - previous <= TOL * theta) break;
    if (!(b > 1.0e-12 * theta)) break;    // an invariant subspace: exact
    beta.push_back(b);
    qprev.swap(q);
    for (int n = 0; n < 3 * nlocal; n++) q[n] = w[n] / b;
  }
  if (iterations) *iterations = MIN(it, MAXITER);
  return PeriShale::velocity_verlet_limit(theta);
}

static const char *estimate_name(int estimate)
{
  switch (estimate) {
    case PairPeriShaleTimestep::DIRECTIONAL:
      return "directional bound";
    case PairPeriShaleTimestep::NETWORK:
      return "network limit";
    default:
      return "Silling-Askari";
  }
}

/* ----------------------------------------------------------------------
   the reference stable time step: computed when the families are built
   (every bond intact), kept across runs and restarts, and computed again
   (from the bonds intact then) only if the bond constants change
------------------------------------------------------------------------- */

void PairPeriShaleTimestep::update_reference(const Context &c, bool force_new)
{
  FixPeriShaleBonds *bonds = c.bonds;
  auto ref = bonds->reference_timesteps();
  std::vector<double> now = c.model->timestep_constants(c.inv_thickness);
  // (the surface correction's factors change the stiffness too)
  if (bonds->surface_factors()) now.push_back(-1.0);
  if (!force_new) {
    if (now == ref.constants) return;
    if (ref.constants.empty() && ref.silling > 0.0) {
      // read from a restart file: the constants are those of the file
      ref.constants = now;
      bonds->set_reference_timesteps(ref);
      return;
    }
  }
  const bool changed = !force_new && !ref.constants.empty();
  ref.silling = family_timestep(c, false);
  ref.directional = family_timestep(c, true);
  ref.network = 0.0;
  ref.constants = now;
  bonds->set_reference_timesteps(ref);
  if (changed && comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: the bond constants changed; stable time step recomputed from "
                   "the intact bonds\n");
}

void PairPeriShaleTimestep::check_timestep(const Context &c)
{
  FixPeriShaleBonds *bonds = c.bonds;
  auto ref = bonds->reference_timesteps();
  if (estimate == NETWORK && !(ref.network > 0.0)) {
    // only when asked for (it costs some tens of force evaluations)
    int iterations = 0;
    const bool reference = !(bonds->dissipated_energy() > 0.0) && bonds->lost_bonds() == 0;
    const double t0 = platform::walltime();
    ref.network = network_timestep(c, &iterations);
    bonds->set_reference_timesteps(ref);
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "PERI_SHALE: stability limit of the bond network 2/omega_max = {:.6g} s "
                     "({} Lanczos iterations, {:.3g} s{})\n",
                     ref.network, iterations, platform::walltime() - t0,
                     reference ? "" : ", from the bonds intact now");
  }
  const double dtcrit = stable(bonds);
  for (auto *f : modify->get_fix_by_style("^peri/shale/timestep"))
    dynamic_cast<FixPeriShaleTimestep *>(f)->apply(dtcrit);
  if (!std::isfinite(dtcrit) || !(dtcrit > 0.0)) return;
  const double dt = update->dt;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE stable time step: dt_crit = {:.6g} s ({}; Silling-Askari {:.6g} s, "
                   "directional bound {:.6g} s); timestep {:.6g} s = {:.4g} dt_crit\n",
                   dtcrit, estimate_name(estimate), ref.silling, ref.directional, dt, dt / dtcrit);
  if (dt > safety * dtcrit) {
    const auto mesg = fmt::format("Pair peri/shale: timestep {:.6g} s exceeds {} x the stable "
                                  "time step {:.6g} s ({}); the run is unstable",
                                  dt, safety, dtcrit, estimate_name(estimate));
    if (check == CHECK_ERROR) error->all(FLERR, mesg);
    if (check == CHECK_WARN && comm->me == 0) error->warning(FLERR, mesg);
  }
}
