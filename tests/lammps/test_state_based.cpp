// The state-based model (materials with nu: the linear peridynamic solid)
// in LAMMPS: the stiffness of a bulk particle (its energy density under
// affine strains, pe/atom) against the lattice sum of the LPS energy and
// the Poisson ratio it gives against nu; the bond-based limit (nu = 1/4 in
// 3d) against the bond-based style, force by force; P and S wave speeds;
// the energy balance of a cracking run; the energy of a cut; bad input.

#include "lammps_test_env.h"

#include "atom.h"
#include "peri_shale_lps.h"
#include "peri_shale_physics.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace PeriShaleTest;
using PeriShale::Model;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 0.5e-3;
constexpr double E_LM = 8.58e9;

std::string material(double e, double nu, double rho = 2550.0)
{
  return fmt::format("pair_coeff * * E {:.17g} G0 100 density {:.17g} nu {:.17g}", e, rho, nu);
}

// the LPS energy density of a bulk particle of the square (2d) or cubic
// lattice of spacing DX, horizon m DX, under the small strain eps (linear
// extensions e = xi n.eps.n), from the lattice sums themselves (A = DX^d)
double lattice_energy(Model model, double m, double e, double nu, const double (&eps)[3][3])
{
  const int dim = PeriShale::model_dimension(model);
  const PeriShale::LpsModuli k = PeriShale::lps_moduli(model, e, nu);
  const double delta = m * DX, a = std::pow(DX, dim);
  const int n = static_cast<int>(std::ceil(m));
  std::vector<std::array<double, 2>> bonds;    // w A, xi, e per partner
  double mw = 0.0, q = 0.0;
  std::vector<double> ws, xs, es;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int l = (dim == 3 ? -n : 0); l <= (dim == 3 ? n : 0); l++) {
        const double d[3] = {i * DX, j * DX, l * DX};
        const double xi = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (xi == 0.0 || xi > delta * (1.0 + 1e-6)) continue;
        double ext = 0.0;
        for (int r = 0; r < 3; r++)
          for (int c = 0; c < 3; c++) ext += d[r] * eps[r][c] * d[c];
        ext /= xi;
        const double wa = PeriShale::lps_influence(xi, delta) * a;
        mw += wa * xi * xi;
        q += wa * xi * ext;
        ws.push_back(wa);
        xs.push_back(xi);
        es.push_back(ext);
      }
  const double theta = dim * q / mw;
  double dev = 0.0;
  for (std::size_t b = 0; b < ws.size(); b++) {
    const double ed = es[b] - theta * xs[b] / dim;
    dev += ws[b] * ed * ed;
  }
  return PeriShale::lps_energy_density(k, theta, mw, dev);
}

// the measured energy density of the central particle of a free plate or
// cube (pe/atom) under the strains: e11, e11 + e22, and the shear g12
struct Measured {
  double w11, w1122, w12;
};
Measured measure(Model model, double m, const std::string &coeff)
{
  const int dim = PeriShale::model_dimension(model);
  const int n = 2 * static_cast<int>(std::ceil(m)) + 5;
  Lammps l;
  if (dim == 2)
    l.cmds(plate_2d(n, n, DX, m * DX, "s s p", 1,
                    model == Model::PLANE_STRAIN ? "model plane_strain" : ""));
  else
    l.cmds(cube_3d(n, DX, m * DX, "s s s", ""));
  l.cmd(coeff);
  long id = -1;
  double best = HUGE_VAL;
  for (int i = 0; i < l.lmp->atom->nlocal; i++) {
    double d = 0.0;
    for (int k = 0; k < dim; k++) d += std::pow(l.lmp->atom->x[i][k] - 0.5 * n * DX, 2);
    if (d < best) {
      best = d;
      id = l.lmp->atom->tag[i];
    }
  }
  l.cmds({"compute pea all pe/atom", "fix ref all store/state 0 x y z",
          fmt::format("group centre id {}", id), "compute w centre reduce sum c_pea",
          "thermo_style custom step c_w", "run 0"});
  auto strained = [&](double e11, double e22, double g12) {
    l.cmds({fmt::format("variable px atom f_ref[1]+({:.17g})*f_ref[1]+({:.17g})*f_ref[2]", e11,
                        0.5 * g12),
            fmt::format("variable py atom f_ref[2]+({:.17g})*f_ref[2]+({:.17g})*f_ref[1]", e22,
                        0.5 * g12),
            "set group all x v_px", "set group all y v_py", "run 0"});
    return l.eval("c_w");
  };
  const double e = 1.0e-6;
  Measured r;
  r.w11 = strained(e, 0.0, 0.0);
  r.w1122 = strained(e, e, 0.0);
  r.w12 = strained(0.0, 0.0, e);
  return r;
}
}    // namespace

// A bulk particle's stiffness is the LPS lattice sum's (to the strain's
// non-linearity, 1e-5), and the Poisson ratio it gives, C12 / (C11 + C12)
// in 3d and plane strain, C12 / C11 in plane stress, is nu to the lattice's
// quadrature of the fourth moments at m = 3 (0.015 in 3d)
TEST(StateBased, PoissonRatioOnTheLattice)
{
  struct Case {
    Model model;
    double nu, tol;
  };
  for (const Case &c : {Case{Model::THREE_D, 0.15, 0.015}, Case{Model::THREE_D, 0.25, 0.015},
                        Case{Model::THREE_D, 0.3, 0.015}, Case{Model::PLANE_STRESS, 0.22, 0.02},
                        Case{Model::PLANE_STRAIN, 0.3, 0.02}}) {
    const double m = 3.0, e = 1.0e-6;
    const Measured w = measure(c.model, m, material(E_LM, c.nu));
    const double c11 = 2.0 * w.w11 / (e * e);
    const double c12 = (w.w1122 - 2.0 * w.w11) / (e * e);
    const double c66 = 2.0 * w.w12 / (e * e);
    const double s11[3][3] = {{e, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const double s12[3][3] = {{0, 0.5 * e, 0}, {0.5 * e, 0, 0}, {0, 0, 0}};
    const double want11 = 2.0 * lattice_energy(c.model, m, E_LM, c.nu, s11) / (e * e);
    const double want66 = 2.0 * lattice_energy(c.model, m, E_LM, c.nu, s12) / (e * e);
    EXPECT_NEAR(c11 / want11, 1.0, 1e-5) << PeriShale::model_name(c.model) << " nu " << c.nu;
    EXPECT_NEAR(c66 / want66, 1.0, 1e-5) << PeriShale::model_name(c.model) << " nu " << c.nu;
    const double nu = (c.model == Model::PLANE_STRESS) ? c12 / c11 : c12 / (c11 + c12);
    // (the continuum's C11, for the record)
    const PeriShale::LpsModuli k = PeriShale::lps_moduli(c.model, E_LM, c.nu);
    const int d = PeriShale::model_dimension(c.model);
    const double m11 = k.bulk + 2.0 * (d - 1.0) / d * k.shear;
    printf("%s nu %.2f: measured nu %.4f, C11 %.4f of the continuum's, C66 %.4f of mu\n",
           PeriShale::model_name(c.model), c.nu, nu, c11 / m11, c66 / k.shear);
    EXPECT_NEAR(nu, c.nu, c.tol) << PeriShale::model_name(c.model);
  }
}

// At the bond-based Poisson ratio (1/4 in 3d) the dilatation drops out and
// the state-based force is the bond-based one with the lattice's weighted
// volume m for the continuum's m0: in a periodic cube (every family full)
// each particle's force is the bond-based style's times m0 / m, to
// round-off, under random displacements
TEST(StateBased, BondBasedLimitIsThePapersModel)
{
  const double m = 3.0, delta = m * DX;
  auto forces = [&](const std::string &coeff) {
    Lammps l;
    l.cmds(cube_3d(8, DX, delta, "p p p", ""));
    l.cmd(coeff);
    l.cmds({"displace_atoms all random 2e-6 2e-6 2e-6 4711 units box", "run 0"});
    std::map<long, std::array<double, 3>> f;
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      f[l.lmp->atom->tag[i]] = {l.lmp->atom->f[i][0], l.lmp->atom->f[i][1], l.lmp->atom->f[i][2]};
    return f;
  };
  const auto bb = forces(fmt::format("pair_coeff * * E {:.17g} G0 100 density 2550", E_LM));
  const auto lps = forces(material(E_LM, 0.25));
  double mlat = 0.0;
  for (int i = -3; i <= 3; i++)
    for (int j = -3; j <= 3; j++)
      for (int k = -3; k <= 3; k++) {
        const double xi = DX * std::sqrt(double(i * i + j * j + k * k));
        if (xi > 0.0 && xi <= delta * (1.0 + 1e-6))
          mlat += PeriShale::lps_influence(xi, delta) * xi * xi * DX * DX * DX;
      }
  const double ratio = PeriShale::lps_weighted_volume(3, delta) / mlat;
  ASSERT_EQ(bb.size(), 512u);
  double worst = 0.0, fmax = 0.0;
  for (const auto &kv : bb) {
    for (int c = 0; c < 3; c++) {
      worst = std::max(worst, std::fabs(lps.at(kv.first)[c] - ratio * kv.second[c]));
      fmax = std::max(fmax, std::fabs(kv.second[c]));
    }
  }
  printf("m0 / m = %.6f; largest force difference %.3g of the largest force\n", ratio,
         worst / fmax);
  EXPECT_GT(fmax, 0.0);
  EXPECT_LT(worst, 1e-9 * fmax);
}

// P and S waves of a long wavelength (k delta = 0.24) in a periodic strip:
// the quarter period of a standing wave gives the speed, which is
// sqrt(C11 / rho) and sqrt(C66 / rho) of the lattice's own stiffness (the
// lattice sums above) to the peridynamic dispersion at this k delta (0.5 %),
// and within the lattice's quadrature (3 %) of the continuum's sqrt(M / rho)
// and sqrt(mu / rho)
TEST(StateBased, WaveSpeeds)
{
  const double m = 3.0, nu = 0.22, rho = 2440.0, e72 = 72.0e9;
  const int nx = 80, ny = 8;
  const double len = nx * DX, kw = 2.0 * PI / len;
  auto quarter_period = [&](bool shear) {
    Lammps l;
    l.cmds(plate_2d(nx, ny, DX, m * DX, "p p p", 1, ""));
    l.cmds({material(e72, nu, rho), fmt::format("set group all density {:.17g}", rho),
            "fix ref all store/state 0 x y"});
    const std::string u = fmt::format("1e-7*sin({:.17g}*f_ref[1])", kw);
    l.cmds({fmt::format("variable px atom f_ref[1]+{}", shear ? "0" : u),
            fmt::format("variable py atom f_ref[2]+{}", shear ? u : "0"), "set group all x v_px",
            "set group all y v_py", "compute pu all property/atom xu yu",
            fmt::format("variable a atom ({})*sin({:.17g}*f_ref[1])",
                        shear ? "c_pu[2]-f_ref[2]" : "c_pu[1]-f_ref[1]", kw),
            "compute amp all reduce sum v_a", "thermo_style custom step c_amp", "fix 1 all nve",
            "timestep 2e-9", "run 0"});
    double prev = l.eval("c_amp"), t = 0.0;
    for (int step = 0; step < 20000; step++) {
      l.cmd("run 10 pre no post no");
      const double now = l.eval("c_amp");
      if (now <= 0.0) return t + 10 * 2e-9 * prev / (prev - now);
      prev = now;
      t += 10 * 2e-9;
    }
    return -1.0;
  };
  const double e = 1.0e-6;
  const double s11[3][3] = {{e, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const double s12[3][3] = {{0, 0.5 * e, 0}, {0.5 * e, 0, 0}, {0, 0, 0}};
  const double c11 = 2.0 * lattice_energy(Model::PLANE_STRESS, m, e72, nu, s11) / (e * e);
  const double c66 = 2.0 * lattice_energy(Model::PLANE_STRESS, m, e72, nu, s12) / (e * e);
  const double cp = (PI / 2.0) / quarter_period(false) / kw;
  const double cs = (PI / 2.0) / quarter_period(true) / kw;
  const double mp = e72 / (1.0 - nu * nu), mu = e72 / (2.0 * (1.0 + nu));
  printf("P wave %.1f m/s: %.4f of the lattice's, %.4f of sqrt(M/rho); S wave %.1f m/s: %.4f of "
         "the lattice's, %.4f of sqrt(mu/rho)\n",
         cp, cp / std::sqrt(c11 / rho), cp / std::sqrt(mp / rho), cs, cs / std::sqrt(c66 / rho),
         cs / std::sqrt(mu / rho));
  EXPECT_NEAR(cp / std::sqrt(c11 / rho), 1.0, 0.005);
  EXPECT_NEAR(cs / std::sqrt(c66 / rho), 1.0, 0.005);
  EXPECT_NEAR(cp / std::sqrt(mp / rho), 1.0, 0.03);
  EXPECT_NEAR(cs / std::sqrt(mu / rho), 1.0, 0.03);
}

// an opening plate that cracks: kinetic + elastic + dissipated energy stay
// the initial kinetic energy (velocity Verlet's error at this step, and
// each broken bond's release counted from the energy density its particle
// had with it and has without it at that step)
TEST(StateBased, EnergyBalanceOfACrackingRun)
{
  auto balance = [](const std::string &coeff, const std::string &dt) {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, ""));
    l.cmds({coeff, "timestep " + dt, "compute en all peri/shale/energy",
            "compute nb all peri/shale/bonds",
            "thermo_style custom step c_en[1] c_en[2] c_en[3] c_nb[2]", "run 0"});
    const double e0 = l.eval("c_en[1]") + l.eval("c_en[2]");
    l.cmd("run " + std::to_string(static_cast<int>(std::lround(8e-6 / std::stod(dt)))));
    const double e1 = l.eval("c_en[1]") + l.eval("c_en[2]") + l.eval("c_en[3]");
    printf("%s dt %s: %g broken bonds, dissipated %.4g of the initial energy; balance %.3g\n",
           coeff.c_str(), dt.c_str(), l.eval("c_nb[2]"), l.eval("c_en[3]") / e0, (e1 - e0) / e0);
    EXPECT_GT(l.eval("c_nb[2]"), 20.0);
    EXPECT_GT(l.eval("c_en[3]"), 0.01 * e0);
    return (e1 - e0) / e0;
  };
  const std::string lps = material(E_LM, 0.2);
  const double b2 = balance(lps, "2e-8"), b1 = balance(lps, "1e-8");
  balance(fmt::format("pair_coeff * * E {:.17g} G0 100 density 2550", E_LM), "2e-8");
  // (velocity Verlet's error, and bonds breaking at a step: the residual
  // falls with the step)
  EXPECT_LT(std::fabs(b2), 1e-2);
  EXPECT_LT(std::fabs(b1), 0.75 * std::fabs(b2));
}

// pulling the halves of a plate apart: the energy the bonds across the line
// released, per unit length, against G0 (the critical stretch's
// derivation: every bond across at s_c), within 3.5 % at m = 3 (the
// lattice's quadrature of the cap fractions and the one-step overshoot;
// measured 1.001, 0.991, 0.970), where the bond-based model misses by 6 %
TEST(StateBased, CutEnergyIsG0)
{
  auto cut = [](const std::string &coeff) {
    Lammps l;
    auto c = plate_2d(40, 40, DX, 3.0 * DX, "p s p", 1, "");
    c.insert(c.end(),
             {coeff, "region upper block INF INF 20 INF INF INF", "group upper region upper",
              "group lower subtract all upper", "compute en all peri/shale/energy",
              "fix up upper move linear 0 1.0 0 units box",
              "fix dn lower move linear 0 -1.0 0 units box", "timestep 1.0e-8", "thermo 0",
              "run 8000"});
    l.cmds(c);
    return l.eval("c_en[3]") / (40 * DX) / 100.0;
  };
  const double bb = cut(fmt::format("pair_coeff * * E {:.17g} G0 100 density 2550", E_LM));
  for (double nu : {0.15, 0.22, 0.3333333333333333}) {
    const double g = cut(material(E_LM, nu));
    printf("cut energy / G0: nu %.3f %.4f (bond-based %.4f)\n", nu, g, bb);
    // (the bond-based model's 0.939 is outside: a bond-based critical
    // stretch in the state-based model would fail here)
    EXPECT_NEAR(g, 1.0, 0.035) << nu;
  }
}

// bad input: a clear error naming the command and the value
TEST(StateBased, BadInput)
{
  auto fails = [](const std::vector<std::string> &extra, const std::string &pair_extra,
                  const std::vector<std::string> &what) {
    auto c = plate_2d(12, 12, DX, 3.0 * DX, "s s p", 2, pair_extra);
    c.insert(c.end(), extra.begin(), extra.end());
    expect_error(c, "run 0", what);
  };
  const std::string a = "pair_coeff 1 1 E 8.58e9 G0 100 density 2550 nu 0.2";
  const std::string a2 = "pair_coeff 2 2 E 8.58e9 G0 100 density 2550 nu 0.2";
  fails({a, "pair_coeff 2 2 E 8.58e9 G0 100 density 2550"}, "",
        {"nu", "type 2", "no Poisson ratio"});
  fails({a, a2 + " strength 20e6"}, "", {"nu", "type 2", "tensile strength"});
  fails({a, a2, "pair_coeff 2 2 bedding 30"}, "", {"nu", "type 2", "anisotropic ply"});
  fails({a, a2}, "calibrate lattice", {"nu", "calibrate lattice"});
  fails({a, "pair_coeff 2 2 E 9e9 G0 100 density 2550 nu 0.2",
         "pair_coeff 1 2 interface G0 20 E 5e9"},
        "", {"nu", "interface 1 2", "modulus"});
  fails({a, a2}, "surface energy", {"surface energy", "nu", "surface none"});
  fails({a, a2, "fix r all peri/shale/adr"}, "", {"peri/shale/adr", "nu"});
  // (nu itself: in (-1, 0.5), a number)
  auto c = plate_2d(12, 12, DX, 3.0 * DX, "s s p", 1, "");
  expect_error(c, "pair_coeff * * E 8.58e9 G0 100 nu 0.5", {"nu", "0.5", "(-1, 0.5)"});
  expect_error(c, "pair_coeff * * E 8.58e9 G0 100 nu high", {"nu", "high"});
}

// nu given after bonds were built bond-based: an error, never a silent mix
TEST(StateBased, PoissonRatioAfterTheBondsExist)
{
  auto c = plate_2d(12, 12, DX, 3.0 * DX, "s s p", 1, "");
  c.insert(c.end(),
           {"pair_coeff * * E 8.58e9 G0 100 density 2550", "run 0",
            "pair_coeff * * E 8.58e9 G0 100 density 2550 nu 0.2"});
  expect_error(c, "run 0", {"nu", "built bond-based"});
}

// a periodic cube of random velocities at f times the stable time step of
// the estimate (pair_style options `estimate`), nu given: steps of velocity
// Verlet, then whether it blew up (the runaway check stopped it, or the
// energy grew tenfold) and the energy over its start
struct CubeRun {
  bool blew = false;
  double energy = 0.0;
};
CubeRun random_cube(double nu, const std::string &estimate, double f, int steps)
{
  Lammps l;
  l.cmds(cube_3d(8, DX, 3.0 * DX, "p p p", "timestep_check no " + estimate));
  l.cmds({fmt::format("pair_coeff * * E 8.58e9 G0 1e6 density 2550 nu {}", nu),
          "velocity all create 1e24 4711 dist gaussian mom yes", "compute en all peri/shale/energy",
          "fix dt all peri/shale/timestep 1.0", "fix 1 all nve", "thermo_style custom step c_en[5]",
          "thermo 0", "run 0", "unfix dt", fmt::format("timestep $({}*dt)", f)});
  const double e0 = l.eval("c_en[5]");
  CubeRun r;
  try {
    l.cmd("run " + std::to_string(steps));
    r.energy = l.eval("c_en[5]") / e0;
    r.blew = !(r.energy < 10.0);
  } catch (std::exception &) {
    r.blew = true;
  }
  return r;
}

// the stable time step with the dilatation's bound: a periodic cube of
// random velocities keeps its energy bounded at the estimate itself
// (safety 1: velocity Verlet's energy error near its limit, 2 to 8 % here,
// the bond-based model's at its estimate alike), and blows up at 4.5 times
// it, at low and high Poisson ratios (measured: it holds to 1.8 to 2.0
// times the estimate up to nu = 0.3, 3.8 times at 0.45; the bond-based
// Silling-Askari estimate 1.66 times; verification.md)
TEST(StateBased, StableAtTheEstimatedTimestep)
{
  for (double nu : {0.1, 0.3, 0.45}) {
    const CubeRun at = random_cube(nu, "", 1.0, 3000), beyond = random_cube(nu, "", 4.5, 3000);
    printf("nu %.2f: energy after 3000 steps at dt_crit %.4g of the initial; at 4.5 x: %s\n", nu,
           at.energy, beyond.blew ? "blew up" : "stable");
    EXPECT_FALSE(at.blew) << nu;
    EXPECT_NEAR(at.energy, 1.0, 0.1) << nu;
    EXPECT_TRUE(beyond.blew) << nu;
  }
}

// the tallies: thermo's global energy and virial (the loops' global sums)
// against LAMMPS's per-atom tallies on the same steps (forced by pe/atom and
// stress/atom computes), serial and on 2 threads, and pe against the energy
// compute's elastic energy over the particles' one area: the same numbers to
// round-off, and the trajectory bitwise the same with or without them
TEST(StateBased, TalliesAgree)
{
  for (const bool omp : {false, true}) {
    double pe[2], pxx[2], sum = 0.0, elastic = 0.0;
    const double area = DX * DX;
    std::map<long, std::array<double, 3>> x[2];
    for (const int peratom : {0, 1}) {
      Lammps l;
      if (omp) l.cmds({"package omp 2", "suffix omp"});
      l.cmds(opening_plate(30, 16, 6.0, ""));
      l.cmds({material(E_LM, 0.2), "compute en all peri/shale/energy"});
      if (peratom)
        l.cmds({"compute pea all pe/atom", "compute sa all stress/atom NULL pair",
                "compute sum all reduce sum c_pea c_sa[1]",
                "thermo_style custom step pe pxx c_en[2] c_sum[1] c_sum[2]"});
      else
        l.cmds({"thermo_style custom step pe pxx c_en[2]"});
      l.cmds({"thermo 50", "run 300"});
      pe[peratom] = l.eval("pe");
      pxx[peratom] = l.eval("pxx");
      if (peratom) sum = l.eval("c_sum[1]");
      elastic = l.eval("c_en[2]");
      for (int i = 0; i < l.lmp->atom->nlocal; i++)
        x[peratom][l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1],
                                           l.lmp->atom->x[i][2]};
    }
    const std::string tag = omp ? "2 threads" : "serial";
    EXPECT_GT(pe[0], 0.0) << tag;
    EXPECT_NEAR(pe[0], pe[1], 1e-12 * pe[1]) << tag;
    EXPECT_NEAR(pxx[0], pxx[1], 1e-10 * std::fabs(pxx[1])) << tag;
    EXPECT_NEAR(sum, pe[1], 1e-12 * pe[1]) << tag;
    EXPECT_NEAR(elastic / area, pe[0], 1e-12 * pe[0]) << tag;
    EXPECT_TRUE(x[0] == x[1]) << tag;
  }
}

// timestep_estimate network with the state-based model: the Lanczos
// iteration on its linearised force (the dilatation of every particle
// linearised too) gives velocity Verlet's limit itself: bounded at 0.9
// times it, blown up at 1.05 times it, at a low and a high Poisson ratio
// (2.4 and 4.1 times the Silling-Askari-type estimate here)
TEST(StateBased, NetworkLimitIsTheStabilityLimit)
{
  for (double nu : {0.1, 0.45})
    for (double f : {0.9, 1.05}) {
      const CubeRun r = random_cube(nu, "timestep_estimate network", f, 6000);
      printf("nu %.2f, %.2f x the network limit: %s\n", nu, f, r.blew ? "blew up" : "bounded");
      EXPECT_EQ(r.blew, f > 1.0) << nu << " " << f;
    }
}
