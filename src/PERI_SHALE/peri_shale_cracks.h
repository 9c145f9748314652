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
  std::vector<int> members;      // indices of its points
  Eigen::Vector3d tip1, tip2;    // tip1: the end with the larger y (then x, then z)
  double span;                   // |tip1 - tip2|
  double width;                  // largest distance of a point from the tip1-tip2 line
};

// Cracks of a set of points, largest first. link > 0. A crack whose width
// (see Crack) exceeds a few horizons has branched: a single crack's damage
// band is about two horizons wide.
std::vector<Crack> find_cracks(const std::vector<Eigen::Vector3d> &points, double link);

// One tip of a crack: its position and the length, along the crack, of the
// branch it ends (for the two ends of the crack's longest path: that path's
// length).
struct CrackTip {
  Eigen::Vector3d x;
  double length;
};

// The tips of every branch of one crack (points: the crack's points, all
// linked). Distances are measured along the crack: over links between
// points closer than link, each as long as the distance it spans. The first
// two tips are the ends of the longest such path (found by two sweeps from
// a point), ordered as Crack::tip1, tip2; then, repeatedly, the point
// farthest along the crack from every path found so far is a new tip, with
// its path to them, while that distance exceeds min_branch (a damage band's
// own half-width must stay below it: about one horizon). At most max_tips.
// With tip_radius > 0 a tip's position is the centroid of the points
// within tip_radius of that farthest point and no more than tip_radius
// nearer along the crack (so it does not jump between the corners of a
// damage band's front; about tip_radius / 2 behind the farthest point).
std::vector<CrackTip> crack_branch_tips(const std::vector<Eigen::Vector3d> &points, double link,
                                        double min_branch, int max_tips, double tip_radius = 0.0);

// Which earlier tip each tip now continues: tips are paired greedily,
// closest pairs first, each earlier tip with at most one tip now, only pairs
// closer than max_distance; the index of the earlier tip, or -1 for a tip
// with no earlier partner (a new branch).
std::vector<int> match_tips(const std::vector<Eigen::Vector3d> &before,
                            const std::vector<Eigen::Vector3d> &now, double max_distance);

}    // namespace PeriShale

#endif
