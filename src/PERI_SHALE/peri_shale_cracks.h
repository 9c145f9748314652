/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Crack identification as pure functions (Eigen, no LAMMPS): damaged
   points are grouped into cracks (points closer than a link distance are in
   the same crack); each crack is reported with its two tips (the ends of
   its longest span) and that span.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_CRACKS_H
#define LMP_PERI_SHALE_CRACKS_H

#include <Eigen/Core>
#include <vector>

namespace PeriShale {

struct Crack {
  int npoints;
  Eigen::Vector3d tip1, tip2;    // tip1: the end with the larger y (then x, then z)
  double span;                   // |tip1 - tip2|
  double width;                  // largest distance of a point from the tip1-tip2 line
};

// Cracks of a set of points, largest first. link > 0. A crack whose width
// (see Crack) exceeds a few horizons has branched: a single crack's damage
// band is about two horizons wide.
std::vector<Crack> find_cracks(const std::vector<Eigen::Vector3d> &points, double link);

}    // namespace PeriShale

#endif
