/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   fix ID group peri/shale/crack segment x1 y1 x2 y2 [segment ...]
   fix ID group peri/shale/crack polygon N x1 y1 z1 ... xN yN zN [polygon ...]
   optional: damage yes|no, bonds cut|broken
------------------------------------------------------------------------- */

#include "fix_peri_shale_crack.h"

#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"

#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

FixPeriShaleCrack::FixPeriShaleCrack(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), damage_flag(1)
{
  // cracks decide which bonds exist: after the families are built it is too late
  for (auto *f : modify->get_fix_by_style(FixPeriShaleBonds::ID)) {
    auto *bonds = dynamic_cast<FixPeriShaleBonds *>(f);
    if (bonds && bonds->built())
      error->all(FLERR,
                 "Fix {} {}: the bond families already exist (they are built at the first "
                 "run or read from a restart file); define cracks before the first run",
                 id, style);
  }
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix peri/shale/crack", error);

  const int dim = domain->dimension;
  int iarg = 3;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "segment") == 0) {
      if (dim != 2) error->all(FLERR, "Fix {} segment is for 2d; use polygon in 3d", style);
      if (iarg + 5 > narg) utils::missing_cmd_args(FLERR, "fix peri/shale/crack segment", error);
      const Eigen::Vector2d a(utils::numeric(FLERR, arg[iarg + 1], false, lmp),
                              utils::numeric(FLERR, arg[iarg + 2], false, lmp));
      const Eigen::Vector2d b(utils::numeric(FLERR, arg[iarg + 3], false, lmp),
                              utils::numeric(FLERR, arg[iarg + 4], false, lmp));
      if ((b - a).norm() == 0.0)
        error->all(FLERR, "Fix {} segment {} {} {} {} has zero length", style, arg[iarg + 1],
                   arg[iarg + 2], arg[iarg + 3], arg[iarg + 4]);
      seg_a.push_back(a);
      seg_b.push_back(b);
      seg_extent.push_back((b - a).lpNorm<Eigen::Infinity>());
      iarg += 5;
    } else if (strcmp(arg[iarg], "polygon") == 0) {
      if (dim != 3) error->all(FLERR, "Fix {} polygon is for 3d; use segment in 2d", style);
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix peri/shale/crack polygon", error);
      const int n = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (n < 3) error->all(FLERR, "Fix {} polygon needs at least 3 vertices, got {}", style, n);
      if (iarg + 2 + 3 * n > narg)
        error->all(FLERR, "Fix {} polygon {} needs {} coordinates, got {}", style, n, 3 * n,
                   narg - iarg - 2);
      std::vector<Eigen::Vector3d> v;
      for (int k = 0; k < n; k++)
        v.emplace_back(utils::numeric(FLERR, arg[iarg + 2 + 3 * k], false, lmp),
                       utils::numeric(FLERR, arg[iarg + 3 + 3 * k], false, lmp),
                       utils::numeric(FLERR, arg[iarg + 4 + 3 * k], false, lmp));
      try {
        polygons.emplace_back(v);
      } catch (std::invalid_argument &e) {
        error->all(FLERR, "Fix {} polygon: {}", style, e.what());
      }
      iarg += 2 + 3 * n;
    } else if (strcmp(arg[iarg], "damage") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix peri/shale/crack damage", error);
      damage_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (strcmp(arg[iarg], "bonds") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix peri/shale/crack bonds", error);
      if (strcmp(arg[iarg + 1], "cut") == 0)
        broken_flag = 0;
      else if (strcmp(arg[iarg + 1], "broken") == 0)
        broken_flag = 1;
      else
        error->all(FLERR, "Fix {} bonds must be cut or broken, got {}", style, arg[iarg + 1]);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix {} keyword {} (expected segment, polygon, damage, bonds)",
                 style, arg[iarg]);
    }
  }
  if (broken_flag && !damage_flag)
    error->all(FLERR,
               "Fix {} bonds broken keeps the cut bonds as broken bonds, which count in the "
               "damage: damage no needs bonds cut",
               style);
  if (seg_a.empty() && polygons.empty())
    error->all(FLERR, "Fix {} needs at least one segment (2d) or polygon (3d)", style);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleCrack::init()
{
  if (modify->get_fix_by_style(FixPeriShaleBonds::ID).empty())
    error->all(FLERR, "Fix {} requires pair style peri/shale", style);
}

/* ---------------------------------------------------------------------- */

bool FixPeriShaleCrack::cuts(const double *p, const double *q) const
{
  if (!seg_a.empty()) {
    const Eigen::Vector2d p2(p[0], p[1]), q2(q[0], q[1]);
    for (std::size_t k = 0; k < seg_a.size(); k++)
      if (!PeriShale::segment_boxes_apart(seg_a[k], seg_b[k], p2, q2, far_margin(k, p2, q2)) &&
          PeriShale::segment_cuts_bond(seg_a[k], seg_b[k], p2, q2))
        return true;
  }
  if (!polygons.empty()) {
    const Eigen::Vector3d p3(p[0], p[1], p[2]), q3(q[0], q[1], q[2]);
    for (const auto &poly : polygons)
      if (poly.cuts_bond(p3, q3)) return true;
  }
  return false;
}

/* ---------------------------------------------------------------------- */

bool FixPeriShaleCrack::end_on_bond(const double *p, const double *q) const
{
  // (2d segments; a polygon's vertices on a bond in 3d are not looked for)
  constexpr double REL = 1.0e-9;
  const Eigen::Vector2d p2(p[0], p[1]), q2(q[0], q[1]);
  const double tol = REL * (q2 - p2).norm();
  for (std::size_t k = 0; k < seg_a.size(); k++) {
    // (tol is far below the margin)
    if (PeriShale::segment_boxes_apart(seg_a[k], seg_b[k], p2, q2, far_margin(k, p2, q2))) continue;
    if (PeriShale::segment_touches_point(p2, q2, seg_a[k], tol) ||
        PeriShale::segment_touches_point(p2, q2, seg_b[k], tol))
      return true;
  }
  return false;
}

/* ---------------------------------------------------------------------- */

bool FixPeriShaleCrack::touches(const double *p) const
{
  constexpr double REL = 1.0e-9;
  const Eigen::Vector2d p2(p[0], p[1]);
  for (std::size_t k = 0; k < seg_a.size(); k++)
    if (PeriShale::segment_touches_point(seg_a[k], seg_b[k], p2,
                                         REL * (seg_b[k] - seg_a[k]).norm()))
      return true;
  const Eigen::Vector3d p3(p[0], p[1], p[2]);
  for (const auto &poly : polygons)
    if (poly.touches_point(p3, REL * poly.size())) return true;
  return false;
}
