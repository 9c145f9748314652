/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(peri/shale/crack,FixPeriShaleCrack);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_CRACK_H
#define LMP_FIX_PERI_SHALE_CRACK_H

#include "fix.h"
#include "peri_shale_family_shaper.h"
#include "peri_shale_geometry.h"

#include <vector>

namespace LAMMPS_NS {

// Pre-existing cracks of a peri/shale body: segments (2D) or planar
// polygons (3D) across which no bond is created when the families are
// built at the first run.
class FixPeriShaleCrack : public Fix, public PeriShaleFamilyShaper {
 public:
  FixPeriShaleCrack(class LAMMPS *, int, char **);
  int setmask() override { return 0; }
  void init() override;

  // the family shaper (peri_shale_family_shaper.h): does any crack of this
  // fix cut the bond from p to q (reference positions)? do the bonds it
  // cuts count as broken in the damage?
  bool cuts_bonds() const override { return true; }
  bool cuts(const double *p, const double *q) const override;
  bool counts_in_damage() const override { return damage_flag != 0; }
  bool keeps_cut_bonds() const override { return broken_flag != 0; }
  bool end_on_bond(const double *p, const double *q) const override;
  // within 1e-9 of a segment's length (a polygon's size) of a crack
  bool touches(const double *p) const override;
  const char *shaper_id() const override { return id; }

 private:
  int damage_flag;
  int broken_flag = 0;    // bonds broken (kept as broken entries) rather than cut
  std::vector<Eigen::Vector2d> seg_a, seg_b;
  std::vector<PeriShale::CrackPolygon> polygons;
  std::vector<double> seg_extent;    // per segment: its largest coordinate extent
  // how far apart segment k's box and a bond's must be for the exact tests
  // to be skipped: 1e-6 of their extents, far beyond those tests' 1e-9 and
  // their round-off
  double far_margin(std::size_t k, const Eigen::Vector2d &p, const Eigen::Vector2d &q) const
  {
    return 1.0e-6 * (seg_extent[k] + (q - p).lpNorm<Eigen::Infinity>());
  }
};

}    // namespace LAMMPS_NS

#endif
#endif
