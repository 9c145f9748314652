/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_cracks.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <tuple>

namespace PeriShale {

namespace {
  int find_root(std::vector<int> &parent, int i)
  {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }

  bool tip_before(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
  {
    return std::make_tuple(a.y(), a.x(), a.z()) > std::make_tuple(b.y(), b.x(), b.z());
  }
}    // namespace

std::vector<Crack> find_cracks(const std::vector<Eigen::Vector3d> &points, double link)
{
  const int n = static_cast<int>(points.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);

  // hash points into cells of size link; link within neighbouring cells
  using Cell = std::tuple<long, long, long>;
  std::map<Cell, std::vector<int>> cells;
  auto cell_of = [link](const Eigen::Vector3d &p) {
    return Cell{std::lround(std::floor(p.x() / link)), std::lround(std::floor(p.y() / link)),
                std::lround(std::floor(p.z() / link))};
  };
  for (int i = 0; i < n; i++) cells[cell_of(points[i])].push_back(i);
  const double link2 = link * link;
  for (int i = 0; i < n; i++) {
    const auto c = cell_of(points[i]);
    for (long dx = -1; dx <= 1; dx++)
      for (long dy = -1; dy <= 1; dy++)
        for (long dz = -1; dz <= 1; dz++) {
          auto it = cells.find(Cell{std::get<0>(c) + dx, std::get<1>(c) + dy, std::get<2>(c) + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j <= i || (points[i] - points[j]).squaredNorm() > link2) continue;
            const int ri = find_root(parent, i), rj = find_root(parent, j);
            if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
          }
        }
  }

  std::map<int, std::vector<int>> members;
  for (int i = 0; i < n; i++) members[find_root(parent, i)].push_back(i);

  std::vector<Crack> cracks;
  for (const auto &kv : members) {
    const auto &idx = kv.second;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int i : idx) centre += points[i];
    centre /= static_cast<double>(idx.size());
    // two sweeps: the point farthest from the centre, then the farthest from it
    auto farthest = [&](const Eigen::Vector3d &from) {
      int best = idx.front();
      double dbest = -1.0;
      for (int i : idx) {
        const double d = (points[i] - from).squaredNorm();
        if (d > dbest) {
          dbest = d;
          best = i;
        }
      }
      return best;
    };
    const int a = farthest(centre);
    const int b = farthest(points[a]);
    Crack c;
    c.npoints = static_cast<int>(idx.size());
    c.tip1 = points[a];
    c.tip2 = points[b];
    if (tip_before(c.tip2, c.tip1)) std::swap(c.tip1, c.tip2);
    c.span = (c.tip1 - c.tip2).norm();
    c.width = 0.0;
    if (c.span > 0.0) {
      const Eigen::Vector3d axis = (c.tip1 - c.tip2) / c.span;
      for (int i : idx) {
        const Eigen::Vector3d d = points[i] - c.tip2;
        c.width = std::max(c.width, (d - d.dot(axis) * axis).norm());
      }
    }
    cracks.push_back(c);
  }
  std::stable_sort(cracks.begin(), cracks.end(), [](const Crack &x, const Crack &y) {
    return x.npoints > y.npoints;
  });
  return cracks;
}

}    // namespace PeriShale
