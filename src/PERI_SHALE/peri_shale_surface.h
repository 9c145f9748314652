/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The surface correction (pair_style peri/shale ... surface energy): a
   particle near a free surface misses part of its family and is softer
   than the bulk (the peridynamic "surface effect"). The energy method of
   Madenci and Oterkus (Peridynamic Theory and Its Applications, Springer
   2014, section 4.2) corrects it: under a uniform uniaxial strain along
   each axis k, particle i's strain energy density W_i^k is compared with
   the bulk's W^k, the particle's factor along k is g_i^k = W^k / W_i^k,
   and a bond i-j of direction n takes the factor

     G_ij = [ sum_k (n_k / gbar_k)^2 ]^(-1/2),  gbar_k = (g_i^k + g_j^k)/2

   (the ellipse, or ellipsoid, through the axis values). Here the energies
   are those of the conical kernel of one homogeneous body over the
   particle's geometric family (every partner within the horizon whose
   type forms bonds, pre-cracks' cuts included): S_i^k = sum_j (1 - xi/
   delta) xi A_j n_k^4, against the same sum over the bulk family of the
   lattice. So the factors depend on the geometry only: a particle with
   a full family has factors exactly 1 (an interface between two
   materials, or a pre-crack, is no surface), and a bond between two such
   particles is not touched. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_SURFACE_H
#define LMP_PERI_SHALE_SURFACE_H

#include "peri_shale_lattice_calibration.h"

namespace PeriShale {

// One partner's contribution to the geometric moments S^k (k < dim) of a
// particle: reference vector d (partner minus particle, not zero), the
// partner's area (2d) or volume (3d) a, the horizon delta
void add_surface_moments(int dim, const double *d, double a, double delta, double *s);

// The bulk family's moments on the lattice `spec` (dim 2 or 3)
void bulk_surface_moments(int dim, double delta, const LatticeSpec &spec, double *s);

// A particle's factors g^k = bulk^k / s^k (exactly 1 for a particle whose
// family is the bulk's: `full`); a particle without partners gets 1
void surface_factors(int dim, const double *s, const double *bulk, bool full, double *g);

// The factor G_ij of a bond of reference vector d between particles of
// factors gi and gj (exactly 1 when both are 1 along every axis)
double surface_bond_factor(int dim, const double *gi, const double *gj, const double *d);

}    // namespace PeriShale

#endif
