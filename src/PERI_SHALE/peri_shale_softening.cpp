/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The bilinear softening bond law (see peri_shale_softening.h).
------------------------------------------------------------------------- */

#include "peri_shale_softening.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace PeriShale {

namespace {
  std::string num(double v)
  {
    char buf[64];
    snprintf(buf, sizeof(buf), "%.6g", v);
    return buf;
  }

  constexpr double PI = 3.14159265358979323846;
  // quadrature points over a quarter of the directions (2d: the angle from
  // x; 3d: mu = cos of the polar angle from x); the kinks of the force
  // where the stretch passes s0 and s1 limit the midpoint rule to about
  // 1e-6 relative
  constexpr int NDIR = 1024;

  // the force of a monotonically loaded bond per unit micro-modulus, as a
  // function of its stretch (its secant stiffness times s)
  double envelope(double s, double s0, double s1)
  {
    if (s <= s0) return s;
    if (s >= s1) return 0.0;
    return s0 * (s1 - s) / (s1 - s0);
  }

  // the axial and lateral stresses (Pa) of the homogeneous strain (ex, ey)
  // (3d: ey = ez, axisymmetric about x)
  void stresses(Model model, double c0, double delta, double s0, double s1, double ex, double ey,
                double &sxx, double &syy)
  {
    double ax = 0.0, ay = 0.0;
    if (model == Model::THREE_D) {
      // sigma_ab = (c0 delta^4 / 40) int g(s) e_a e_b dOmega; with
      // mu = cos(polar angle): dOmega = dmu dpsi, e_x^2 = mu^2, the psi
      // mean of e_y^2 = (1 - mu^2) / 2; both hemispheres
      for (int k = 0; k < NDIR; k++) {
        const double mu = (k + 0.5) / NDIR;
        const double m2 = mu * mu;
        const double g = envelope(ex * m2 + ey * (1.0 - m2), s0, s1);
        ax += g * m2;
        ay += g * 0.5 * (1.0 - m2);
      }
      const double w = (c0 * std::pow(delta, 4) / 40.0) * 2.0 * (2.0 * PI) / NDIR;
      sxx = w * ax;
      syy = w * ay;
      return;
    }
    // 2d: sigma_ab = (c0 delta^3 / 24) int_0^{2 pi} g(s) e_a e_b dtheta
    static const std::vector<double> cos2 = [] {
      std::vector<double> t(NDIR);
      for (int k = 0; k < NDIR; k++) {
        const double c = std::cos((k + 0.5) * (0.5 * PI) / NDIR);
        t[k] = c * c;
      }
      return t;
    }();
    for (int k = 0; k < NDIR; k++) {
      const double c2 = cos2[k];
      const double g = envelope(ex * c2 + ey * (1.0 - c2), s0, s1);
      ax += g * c2;
      ay += g * (1.0 - c2);
    }
    const double w = (c0 * delta * delta * delta / 24.0) * 4.0 * (0.5 * PI) / NDIR;
    sxx = w * ax;
    syy = w * ay;
  }
}    // namespace

double softening_dissipation(double c, double xi, double s0, double s1, double kappa)
{
  if (!(kappa > s0)) return 0.0;
  if (!(kappa < s1)) return 0.5 * c * xi * s0 * s1;
  return 0.5 * c * xi * s0 * s1 * (kappa - s0) / (s1 - s0);
}

double uniaxial_stress(Model model, double c0, double delta, double s0, double s1, double eps)
{
  if (!(eps > 0.0)) return 0.0;
  // the lateral strain that frees the lateral stress, by bisection in
  // [-eps, 0] (the lateral stress is negative at -eps, >= 0 at 0)
  double lo = -eps, hi = 0.0, sxx = 0.0, syy = 0.0;
  for (int it = 0; it < 52; it++) {
    const double mid = 0.5 * (lo + hi);
    stresses(model, c0, delta, s0, s1, eps, mid, sxx, syy);
    if (syy > 0.0)
      hi = mid;
    else
      lo = mid;
  }
  stresses(model, c0, delta, s0, s1, eps, 0.5 * (lo + hi), sxx, syy);
  return sxx;
}

double uniaxial_modulus(Model model, double c0, double delta)
{
  // the elastic slope (every bond below s0 for a small strain)
  const double e = 1.0e-6;
  return uniaxial_stress(model, c0, delta, 1.0, 2.0, e) / e;
}

double peak_uniaxial_stress(Model model, double c0, double delta, double s0, double s1)
{
  if (!(s1 > s0)) return uniaxial_modulus(model, c0, delta) * s0;
  // a scan of the softening range, then golden sections about its best
  // point (the response is smooth there)
  const int n = 48;
  double best = 0.0;
  int kbest = 0;
  for (int k = 0; k <= n; k++) {
    const double e = s0 + (s1 - s0) * k / n;
    const double s = uniaxial_stress(model, c0, delta, s0, s1, e);
    if (s > best) {
      best = s;
      kbest = k;
    }
  }
  double a = s0 + (s1 - s0) * std::max(kbest - 1, 0) / n;
  double b = s0 + (s1 - s0) * std::min(kbest + 1, n) / n;
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - gr * (b - a), d = a + gr * (b - a);
  double fc = uniaxial_stress(model, c0, delta, s0, s1, c);
  double fd = uniaxial_stress(model, c0, delta, s0, s1, d);
  for (int it = 0; it < 36; it++) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - gr * (b - a);
      fc = uniaxial_stress(model, c0, delta, s0, s1, c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + gr * (b - a);
      fd = uniaxial_stress(model, c0, delta, s0, s1, d);
    }
  }
  return std::max({best, fc, fd});
}

double max_softening_strength(Model model, double c0, double delta, double sc)
{
  return uniaxial_modulus(model, c0, delta) * sc;
}

SofteningLaw softening_law(Model model, double c0, double delta, double sc, double strength)
{
  // (some 0.2 s each: the pair style calibrates at every init, so the
  // laws found are kept; the same inputs give the same bits)
  struct Key {
    Model model;
    double c0, delta, sc, strength;
    SofteningLaw law;
  };
  static std::mutex lock;
  static std::vector<Key> found;
  {
    std::lock_guard<std::mutex> hold(lock);
    for (const Key &k : found)
      if (k.model == model && k.c0 == c0 && k.delta == delta && k.sc == sc &&
          k.strength == strength)
        return k.law;
  }
  const SofteningLaw law = find_softening_law(model, c0, delta, sc, strength);
  std::lock_guard<std::mutex> hold(lock);
  if (found.size() > 256) found.clear();
  found.push_back({model, c0, delta, sc, strength, law});
  return law;
}

SofteningLaw find_softening_law(Model model, double c0, double delta, double sc, double strength)
{
  const double smax = max_softening_strength(model, c0, delta, sc);
  if (!(strength > 0.0) || !std::isfinite(strength))
    throw std::invalid_argument("the strength must be > 0 (Pa), got " + num(strength));
  if (strength > smax * (1.0 + 1.0e-12))
    throw std::invalid_argument(
        "the strength " + num(strength) +
        " Pa is above what a bond of this fracture energy can carry at this horizon (" + num(smax) +
        " Pa, the brittle law's strength E sc): raise G0, lower the strength or the horizon");
  SofteningLaw law;
  if (strength >= smax) {
    law.s0 = law.s1 = sc;
    return law;
  }
  // with x = sc / s0 >= 1 (s1 = x sc), the peak over E2 sc is a
  // decreasing function of x, 1 at x = 1: bracket, then bisect on log x
  const double e2 = uniaxial_modulus(model, c0, delta);
  auto ratio = [&](double x) {
    return peak_uniaxial_stress(model, c0, delta, sc / x, sc * x) / (e2 * sc);
  };
  const double target = strength / smax;
  double lo = 1.0, hi = 2.0;
  while (ratio(hi) > target) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1.0e8)
      throw std::invalid_argument("the strength " + num(strength) +
                                  " Pa is too small for a softening bond of this fracture energy");
  }
  for (int it = 0; it < 60 && hi / lo > 1.0 + 1.0e-11; it++) {
    const double mid = std::sqrt(lo * hi);
    if (ratio(mid) > target)
      lo = mid;
    else
      hi = mid;
  }
  const double x = std::sqrt(lo * hi);
  law.s0 = sc / x;
  law.s1 = sc * x;
  return law;
}

}    // namespace PeriShale
