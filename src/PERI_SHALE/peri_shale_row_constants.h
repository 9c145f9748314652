/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   What the bond rows derive from the bond model and the reference
   positions whenever their partner indices are refreshed: each entry's
   stiffness for the kernel (and, with anisotropic plies, its direction
   factor, its breaking stretch and each row's smallest one), and the
   reference lengths of rows that arrived with their partner IDs only
   (restart files of format 5, migration), with the arithmetic the
   families were built with, so the same bits. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_ROW_CONSTANTS_H
#define LMP_PERI_SHALE_ROW_CONSTANTS_H

namespace PeriShale {

class EntryConstants;
class BondModel;

// the rows and the particles they name (links as local indices)
struct RowInputs {
  int nrows = 0;                       // rows to fill (the local particles)
  const int *npartner = nullptr;       // entries per row
  int *const *link = nullptr;          // partner index (< 0: broken)
  const int *type = nullptr;           // per particle (local and ghost)
  const double *vfrac = nullptr;       // volume (m^3; area times thickness in 2d)
  double *const *x0 = nullptr;         // reference positions
  double inv_thickness = 1.0;          // 1 / the 2d thickness (1 in 3d)
  const double *ref_prd = nullptr;     // the reference box's lengths
  const int *periodicity = nullptr;    // per axis: periodic
  int nthreads = 1;                    // OpenMP threads for the stiffnesses (the same bits)
};

// K = c(xi) A_j / xi of every entry (into c, which holds the lengths xi) (0 when broken), times its
// softening factor where the entry's damage kappa (not null: the softening
// law) is above 0. With per-entry factors (gbond not null: anisotropic
// plies, or Weibull heterogeneity with wfac, 3 per local and ghost atom:
// modulus and strength factors, one unused) also each entry's micro-modulus factor g
// (0 when broken; the plies' times the bond's mean modulus factor), its
// stretch sbond (infinite when broken): where it breaks (the plies' times
// the bond's smaller strength factor) or, for a softening pair, where it
// starts to soften (the pair's onset times that factor), and each row's
// smallest in smin_row. With sfac (3 per local and ghost atom: the surface
// correction's factors along the axes, peri_shale_surface.h) g also takes
// the bond's surface factor.
void row_constants(const BondModel &model, const RowInputs &in, EntryConstants &c,
                   double *const *gbond, double *const *sbond, double *smin_row,
                   const double *const *kappa = nullptr, const double *wfac = nullptr,
                   const double *sfac = nullptr);

// the stiffness of an entry between types it and jt of reference length xi
// to a partner of area (volume) aj, with factor g, softening from s0 to s1
// and damage kappa: the one expression the kernel's exact row and
// row_constants() both use (the same bits)
double softened_stiffness(const BondModel &model, int it, int jt, double xi, double aj, double g,
                          double s0, double s1, double kappa);

// the reference lengths of every row whose lengths are NaN (a row read or
// received has all of them NaN), from the two reference positions; broken
// entries keep theirs
void restore_reference_lengths(const RowInputs &in, EntryConstants &c);

}    // namespace PeriShale

#endif
