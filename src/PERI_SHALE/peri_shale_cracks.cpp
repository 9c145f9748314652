/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_cracks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <utility>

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

  // index of cell c in the dense table of the cells lo .. hi
  std::size_t cell_index(const std::array<long, 3> &c, const std::array<long, 3> &lo,
                         const std::array<long, 3> &hi)
  {
    const auto nx = static_cast<std::size_t>(hi[0] - lo[0] + 1);
    const auto ny = static_cast<std::size_t>(hi[1] - lo[1] + 1);
    return (static_cast<std::size_t>(c[2] - lo[2]) * ny + static_cast<std::size_t>(c[1] - lo[1])) *
        nx +
        static_cast<std::size_t>(c[0] - lo[0]);
  }

  // links of each point to the points closer than link, point by point (the
  // links of point i are to[first[i]] .. to[first[i + 1] - 1])
  struct Links {
    std::vector<int> first;
    std::vector<std::pair<int, double>> to;
    int size() const { return static_cast<int>(first.size()) - 1; }
  };

  // (cells of size link; for each point the 27 cells around its own, in a
  // fixed order, and in each cell its points by index: the order of the
  // links, which the shortest paths' ties depend on, is that of the points)
  Links links_of(const std::vector<Eigen::Vector3d> &points, double link)
  {
    const int n = static_cast<int>(points.size());
    Links out;
    out.first.assign(n + 1, 0);
    if (n == 0) return out;
    using Cell = std::array<long, 3>;
    std::vector<Cell> cell(n);
    Cell lo{}, hi{};
    for (int i = 0; i < n; i++) {
      for (int d = 0; d < 3; d++) cell[i][d] = std::lround(std::floor(points[i][d] / link));
      for (int d = 0; d < 3; d++) {
        lo[d] = (i == 0) ? cell[i][d] : std::min(lo[d], cell[i][d]);
        hi[d] = (i == 0) ? cell[i][d] : std::max(hi[d], cell[i][d]);
      }
    }
    // the occupied cells, in the order of their coordinates: each cell's
    // points are a range of `order` (by index within a cell)
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int i, int j) {
      return cell[i] < cell[j];
    });
    std::vector<Cell> keys;
    std::vector<int> start;
    for (int k = 0; k < n; k++)
      if (k == 0 || cell[order[k]] != cell[order[k - 1]]) {
        keys.push_back(cell[order[k]]);
        start.push_back(k);
      }
    start.push_back(n);
    // a dense table of the cells when the points' box of cells is small
    // (a lattice of damaged particles), else a search in the sorted keys
    double ncells = 1.0;
    for (int d = 0; d < 3; d++) ncells *= static_cast<double>(hi[d] - lo[d] + 1);
    const bool dense = ncells <= 8.0 * n + 4096.0;
    std::vector<int> table;
    if (dense) {
      table.assign(static_cast<std::size_t>(ncells), -1);
      for (int c = 0; c < static_cast<int>(keys.size()); c++)
        table[cell_index(keys[c], lo, hi)] = c;
    }
    auto find = [&](const Cell &c) -> int {
      for (int d = 0; d < 3; d++)
        if (c[d] < lo[d] || c[d] > hi[d]) return -1;
      if (dense) return table[cell_index(c, lo, hi)];
      const auto it = std::lower_bound(keys.begin(), keys.end(), c);
      return (it != keys.end() && *it == c) ? static_cast<int>(it - keys.begin()) : -1;
    };
    const double link2 = link * link;
    for (int i = 0; i < n; i++) {
      for (long dx = -1; dx <= 1; dx++)
        for (long dy = -1; dy <= 1; dy++)
          for (long dz = -1; dz <= 1; dz++) {
            const int c = find(Cell{cell[i][0] + dx, cell[i][1] + dy, cell[i][2] + dz});
            if (c < 0) continue;
            for (int k = start[c]; k < start[c + 1]; k++) {
              const int j = order[k];
              if (j == i) continue;
              const double d2 = (points[i] - points[j]).squaredNorm();
              if (d2 <= link2) out.to.emplace_back(j, std::sqrt(d2));
            }
          }
      out.first[i + 1] = static_cast<int>(out.to.size());
    }
    return out;
  }

  // distances along the links from a set of sources (Dijkstra), with the
  // predecessor of each point on its shortest path
  void distances_from(const Links &adj, const std::vector<int> &sources, std::vector<double> &dist,
                      std::vector<int> &pred)
  {
    const int n = adj.size();
    dist.assign(n, HUGE_VAL);
    pred.assign(n, -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int s : sources) {
      dist[s] = 0.0;
      queue.emplace(0.0, s);
    }
    while (!queue.empty()) {
      const auto [d, i] = queue.top();
      queue.pop();
      if (d > dist[i]) continue;
      for (int k = adj.first[i]; k < adj.first[i + 1]; k++) {
        const auto [j, w] = adj.to[k];
        if (d + w < dist[j]) {
          dist[j] = d + w;
          pred[j] = i;
          queue.emplace(dist[j], j);
        }
      }
    }
  }

  // the reachable point farthest from the sources (lowest index on ties)
  int farthest_point(const std::vector<double> &dist)
  {
    int best = -1;
    for (int i = 0; i < static_cast<int>(dist.size()); i++)
      if (dist[i] < HUGE_VAL && (best < 0 || dist[i] > dist[best])) best = i;
    return best;
  }
}    // namespace

std::vector<CrackTip> crack_branch_tips(const std::vector<Eigen::Vector3d> &points, double link,
                                        double min_branch, int max_tips, double tip_radius)
{
  std::vector<CrackTip> tips;
  const int n = static_cast<int>(points.size());
  if (n == 0 || max_tips < 1) return tips;
  const auto adj = links_of(points, link);
  std::vector<double> dist;
  std::vector<int> pred;
  // a tip's position: the centroid of the front around its farthest point
  auto front = [&](int f) -> Eigen::Vector3d {
    if (!(tip_radius > 0.0)) return points[f];
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int i = 0; i < n; i++)
      if (dist[i] >= dist[f] - tip_radius && (points[i] - points[f]).norm() <= tip_radius) {
        sum += points[i];
        count++;
      }
    return sum / count;
  };
  // the longest path: farthest from point 0, then farthest from that one
  distances_from(adj, {0}, dist, pred);
  const int a = farthest_point(dist);
  distances_from(adj, {a}, dist, pred);
  const int b = farthest_point(dist);
  const double main_length = dist[b];
  const Eigen::Vector3d xb = front(b);
  std::vector<double> dist_a = dist;
  {
    std::vector<int> pred_b;
    distances_from(adj, {b}, dist, pred_b);
  }
  const Eigen::Vector3d xa = front(a);
  dist.swap(dist_a);
  std::vector<char> on_path(n, 0);
  std::vector<int> path;
  for (int i = b; i >= 0; i = pred[i]) {
    on_path[i] = 1;
    path.push_back(i);
  }
  CrackTip ta{xa, main_length}, tb{xb, main_length};
  if (tip_before(tb.x, ta.x)) std::swap(ta, tb);
  tips.push_back(ta);
  if (b != a && max_tips > 1) tips.push_back(tb);
  // branches: the point farthest along the crack from every path so far
  while (static_cast<int>(tips.size()) < max_tips) {
    distances_from(adj, path, dist, pred);
    const int f = farthest_point(dist);
    if (f < 0 || !(dist[f] > min_branch)) break;
    tips.push_back(CrackTip{front(f), dist[f]});
    for (int i = f; i >= 0 && !on_path[i]; i = pred[i]) {
      on_path[i] = 1;
      path.push_back(i);
    }
  }
  return tips;
}

std::vector<int> match_tips(const std::vector<Eigen::Vector3d> &before,
                            const std::vector<Eigen::Vector3d> &now, double max_distance)
{
  std::vector<int> match(now.size(), -1);
  std::vector<std::tuple<double, int, int>> pairs;
  for (int i = 0; i < static_cast<int>(now.size()); i++)
    for (int j = 0; j < static_cast<int>(before.size()); j++) {
      const double d = (now[i] - before[j]).norm();
      if (d < max_distance) pairs.emplace_back(d, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> used_now(now.size(), 0), used_before(before.size(), 0);
  for (const auto &[d, i, j] : pairs) {
    if (used_now[i] || used_before[j]) continue;
    used_now[i] = used_before[j] = 1;
    match[i] = j;
  }
  return match;
}

std::vector<Crack> find_cracks(const std::vector<Eigen::Vector3d> &points, double link)
{
  const int n = static_cast<int>(points.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);

  // points closer than link are in the same crack
  const auto adj = links_of(points, link);
  for (int i = 0; i < n; i++)
    for (int k = adj.first[i]; k < adj.first[i + 1]; k++) {
      const int j = adj.to[k].first;
      if (j <= i) continue;
      const int ri = find_root(parent, i), rj = find_root(parent, j);
      if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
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
    c.members = idx;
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
