/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   What the bond rows derive from the model and the reference positions
   (see peri_shale_row_constants.h).
------------------------------------------------------------------------- */

#include "peri_shale_row_constants.h"

#include "peri_shale_bond_model.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_entry_constants.h"
#include "peri_shale_geometry.h"
#include "peri_shale_surface.h"
#include "peri_shale_weibull.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace PeriShale {

namespace {
  // the minimum image of a reference-position difference
  void reference_vector(const RowInputs &in, int i, int j, double *d)
  {
    for (int c = 0; c < 3; c++) d[c] = in.x0[j][c] - in.x0[i][c];
    periodic_minimum_image(d, in.ref_prd, in.periodicity);
  }
}    // namespace

double softened_stiffness(const BondModel &model, int it, int jt, double xi, double aj, double g,
                          double s0, double s1, double kappa)
{
  return model.entry_stiffness(it, jt, xi, aj, g) * softening_factor(s0, s1, kappa);
}

void row_constants(const BondModel &model, const RowInputs &in, EntryConstants &c,
                   double *const *gbond, double *const *sbond, double *smin_row,
                   const double *const *kappa, const double *wfac, const double *sfac)
{
  const int dim = model_dimension(model.model());
  const bool entries = gbond != nullptr;
  // row i's stiffnesses into kbond from its lengths xi (and its per-entry
  // factors, stretches and smallest stretch); writes row i's only
  auto row_k = [&](int i, const double *xi, double *kbond) {
    const int itype = in.type[i];
    double smin = HUGE_VAL;
    for (int k = 0; k < in.npartner[i]; k++) {
      const int j = in.link[i][k];
      if (j < 0) {
        kbond[k] = 0.0;
        if (entries) {
          gbond[i][k] = 0.0;
          sbond[i][k] = HUGE_VAL;
        }
        continue;
      }
      const int jtype = in.type[j];
      const double aj = in.vfrac[j] * in.inv_thickness;
      const bool damaged = kappa && kappa[i][k] > 0.0;
      if (!entries) {
        if (damaged)
          kbond[k] = softened_stiffness(model, itype, jtype, xi[k], aj, 1.0,
                                        model.softening_onset(itype, jtype),
                                        model.softening_end(itype, jtype), kappa[i][k]);
        else
          kbond[k] = model.entry_stiffness(itype, jtype, xi[k], aj);
        continue;
      }
      double d[3];
      reference_vector(in, i, j, d);
      const BondFactors fac = model.factors(itype, jtype, d);
      double g = fac.g, ws = 1.0;
      if (wfac) {
        g *= bond_modulus_factor(wfac[3 * i], wfac[3 * j]);
        ws = bond_strength_factor(wfac[3 * i + 1], wfac[3 * j + 1]);
      }
      if (sfac) g *= surface_bond_factor(dim, sfac + 3 * i, sfac + 3 * j, d);
      gbond[i][k] = g;
      if (model.softens(itype, jtype)) {
        // (softening pairs are isotropic: fac.q is 1)
        const double s0 = model.softening_onset(itype, jtype) * ws;
        sbond[i][k] = s0;
        kbond[k] = damaged
            ? softened_stiffness(model, itype, jtype, xi[k], aj, g, s0,
                                 model.entry_softening_end(itype, jtype, s0), kappa[i][k])
            : model.entry_stiffness(itype, jtype, xi[k], aj, g);
      } else {
        sbond[i][k] = model.entry_breaking_stretch(itype, jtype, fac.q) * ws;
        kbond[k] = model.entry_stiffness(itype, jtype, xi[k], aj, g);
      }
      smin = std::min(smin, sbond[i][k]);
    }
    if (entries) smin_row[i] = smin;
  };
  // (each row's lengths as c holds them, its new stiffnesses into kbond)
  int width = 0;
  for (int i = 0; i < in.nrows; i++) width = std::max(width, in.npartner[i]);
  c.begin_refresh();
  const int nparts = (in.nthreads > 1 && in.nrows > 4096) ? in.nthreads : 1;
  if (nparts == 1) {
    std::vector<double> knew(width);
    for (int i = 0; i < in.nrows; i++) {
      const double *xi = c.refresh_lengths(i, in.npartner[i]);
      row_k(i, xi, knew.data());
      c.refresh_row(i, in.npartner[i], knew.data());
    }
  } else {
    // (OpenMP threads: the stiffnesses of a chunk of rows on the threads,
    // then the chunk's rows into c in order on one thread, so c's table
    // numbers its pairs as with one thread)
    constexpr int CHUNK = 2048;
    std::vector<double> xbuf(static_cast<std::size_t>(CHUNK) * width),
        kbuf(static_cast<std::size_t>(CHUNK) * width);
    for (int r0 = 0; r0 < in.nrows; r0 += CHUNK) {
      const int r1 = std::min(in.nrows, r0 + CHUNK);
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nparts) schedule(static)
#endif
      for (int i = r0; i < r1; i++) {
        double *xi = xbuf.data() + static_cast<std::size_t>(i - r0) * width;
        c.refresh_lengths_into(i, in.npartner[i], xi);
        row_k(i, xi, kbuf.data() + static_cast<std::size_t>(i - r0) * width);
      }
      for (int i = r0; i < r1; i++) {
        c.refresh_lengths(i, in.npartner[i]);
        c.refresh_row(i, in.npartner[i], kbuf.data() + static_cast<std::size_t>(i - r0) * width);
      }
    }
  }
  c.end_refresh();
}

void restore_reference_lengths(const RowInputs &in, EntryConstants &c)
{
  for (int i = 0; i < in.nrows; i++) {
    if (in.npartner[i] == 0 || !std::isnan(c.xi(i, 0))) continue;
    for (int k = 0; k < in.npartner[i]; k++) {
      if (!std::isnan(c.xi(i, k))) continue;
      const int j = in.link[i][k];
      if (j < 0) continue;
      double d[3];
      reference_vector(in, i, j, d);
      c.set_xi(i, k, bond_vector_length(d));
    }
  }
}

}    // namespace PeriShale
