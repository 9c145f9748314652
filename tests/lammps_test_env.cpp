// PERI_SHALE tests: a small harness around a LAMMPS instance.
#include "lammps_test_env.h"

#include "atom.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "input.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "variable.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdlib>

namespace PeriShaleTest {

std::string potential_file()
{
  return std::string(PERI_SHALE_POTENTIALS) + "/shale.peri_shale";
}

std::string scratch_dir()
{
  return PERI_SHALE_TEST_TMP;
}

Lammps::Lammps(MPI_Comm comm, const std::string &logfile)
{
  const bool verbose = std::getenv("PERI_SHALE_TEST_VERBOSE") != nullptr;
  std::vector<const char *> args = {"peri_shale_test", "-log", logfile.c_str(), "-nocite"};
  if (!verbose) {
    args.push_back("-screen");
    args.push_back("none");
  }
  lmp =
      new LAMMPS_NS::LAMMPS(static_cast<int>(args.size()), const_cast<char **>(args.data()), comm);
}

Lammps::~Lammps()
{
  delete lmp;
}

void Lammps::cmd(const std::string &line)
{
  lmp->input->one(line);
}

void Lammps::cmds(const std::vector<std::string> &lines)
{
  for (const auto &l : lines) cmd(l);
}

double Lammps::eval(const std::string &expr)
{
  cmd("variable peri_shale_eval equal " + expr);
  char name[] = "peri_shale_eval";
  return lmp->input->variable->compute_equal(lmp->input->variable->find(name));
}

std::vector<std::string> plate_2d(int nx, int ny, double dx, double delta,
                                  const std::string &boundary, int ntypes,
                                  const std::string &pair_extra)
{
  char buf[256];
  std::vector<std::string> c = {"units si", "dimension 2", "boundary " + boundary,
                                "atom_style peri", "atom_modify map array"};
  snprintf(buf, sizeof(buf), "lattice sq %.17g", dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region box block 0 %d 0 %d -0.5 0.5", nx, ny);
  c.emplace_back(buf);
  c.emplace_back("create_box " + std::to_string(ntypes) + " box");
  c.emplace_back("create_atoms 1 box");
  c.emplace_back("set group all density 2550");
  snprintf(buf, sizeof(buf), "set group all volume %.17g", dx * dx * dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "pair_style peri/shale %.17g %s", delta, pair_extra.c_str());
  c.emplace_back(buf);
  return c;
}

std::vector<std::string> cube_3d(int n, double dx, double delta, const std::string &boundary,
                                 const std::string &pair_extra)
{
  char buf[256];
  std::vector<std::string> c = {"units si", "dimension 3", "boundary " + boundary,
                                "atom_style peri", "atom_modify map array"};
  snprintf(buf, sizeof(buf), "lattice sc %.17g", dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region box block 0 %d 0 %d 0 %d", n, n, n);
  c.emplace_back(buf);
  c.insert(c.end(), {"create_box 1 box", "create_atoms 1 box", "set group all density 2550"});
  snprintf(buf, sizeof(buf), "set group all volume %.17g", dx * dx * dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "pair_style peri/shale %.17g %s", delta, pair_extra.c_str());
  c.emplace_back(buf);
  return c;
}

std::vector<std::string> fluid_strip(int na, const std::string &pair_extra)
{
  const double dx = 0.5e-3, a = na * dx, b = 2 * a, yc = 4 * na * dx, tie = 1.0e-4 * dx;
  char buf[512];
  std::vector<std::string> c = {"units si", "dimension 2", "boundary p s p", "atom_style peri",
                                "atom_modify map array"};
  snprintf(buf, sizeof(buf), "lattice sq %.17g origin 0.5 0.5 0.0", dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region box block 0 %d 0 %d -0.5 0.5", 4 * na, 8 * na);
  c.emplace_back(buf);
  c.insert(c.end(), {"create_box 1 box", "create_atoms 1 box", "set group all density 2550"});
  snprintf(buf, sizeof(buf), "set group all volume %.17g", dx * dx * dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "pair_style peri/shale %.17g %s", 4 * dx, pair_extra.c_str());
  c.emplace_back(buf);
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  snprintf(buf, sizeof(buf),
           "fix notch all peri/shale/crack segment %.17g %.17g %.17g %.17g bonds broken",
           b - a - tie, yc, b + a + tie, yc);
  c.emplace_back(buf);
  return c;
}

std::string fluid_fix(int na, const std::string &control, const std::string &id)
{
  const double dx = 0.5e-3;
  char buf[256];
  snprintf(buf, sizeof(buf), "fix %s all peri/shale/fluid %.17g %.17g 0 %s", id.c_str(),
           2 * na * dx, 4 * na * dx, control.c_str());
  return buf;
}

std::vector<std::string> opening_plate(int nx, int ny, double v, const std::string &pair_extra)
{
  const double dx = 0.5e-3;
  auto c = plate_2d(nx, ny, dx, 4 * dx, "s s p", 1, pair_extra);
  char buf[128];
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  c.emplace_back("region upper block INF 12 8 INF INF INF");
  c.emplace_back("group upper region upper");
  c.emplace_back("region lower block INF 12 INF 8 INF INF");
  c.emplace_back("group lower region lower");
  snprintf(buf, sizeof(buf), "velocity upper set 0 %.17g 0 units box", v);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "velocity lower set 0 %.17g 0 units box", -v);
  c.emplace_back(buf);
  c.emplace_back("timestep 2.0e-8");
  c.emplace_back("fix 1 all nve");
  return c;
}

BondSummaryCheck check_bond_summary(LAMMPS_NS::LAMMPS *lmp)
{
  BondSummaryCheck c;
  auto *atom = lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  if (!fix) {
    c.mismatches = -1;
    return c;
  }
  for (int i = 0; i < atom->nlocal; i++) {
    int nb = 0, ni = 0;
    double v = 0.0;
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const int j = fix->partner_index()[i][k];
      if (fix->partner_tag(i, k) <= 0) {
        nb++;
      } else if (j >= 0) {
        ni++;
        v += atom->vfrac[j];
      }
    }
    int n = -1;
    const double dv = std::fabs(fix->intact_volume(i, &n) - v) / atom->vfrac[i];
    if (nb != fix->nbroken_of()[i] || ni != n || dv > 1e-13) c.mismatches++;
    c.worst_volume = worst_of(c.worst_volume, dv);
    c.broken_entries += nb;
  }
  return c;
}

std::string expect_error(const std::vector<std::string> &setup, const std::string &bad,
                         const std::vector<std::string> &needles)
{
  Lammps l;
  l.cmds(setup);
  std::string msg;
  try {
    l.cmd(bad);
  } catch (LAMMPS_NS::LAMMPSException &e) {
    msg = e.what();
  }
  EXPECT_FALSE(msg.empty()) << "no error for: " << bad;
  for (const auto &n : needles)
    EXPECT_NE(msg.find(n), std::string::npos)
        << "error for '" << bad << "' lacks '" << n << "': " << msg;
  return msg;
}

LAMMPS_NS::PairPeriShale *pair_of(Lammps &l)
{
  return dynamic_cast<LAMMPS_NS::PairPeriShale *>(l.lmp->force->pair);
}

LAMMPS_NS::FixPeriShaleBonds *bonds_of(Lammps &l)
{
  return dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
}

TaggedState tagged_snapshot(Lammps &l)
{
  TaggedState s;
  auto *atom = l.lmp->atom;
  auto *fix = bonds_of(l);
  for (int i = 0; i < atom->nlocal; i++) {
    s.atoms[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2],
                             atom->v[i][0], atom->v[i][1], atom->v[i][2]};
    for (int k = 0; k < fix->npartner_of()[i]; k++)
      if (fix->partner_tag(i, k) < 0) s.broken.insert({atom->tag[i], -fix->partner_tag(i, k)});
  }
  return s;
}

double notched_plate_crack_slope(const std::vector<std::string> &before,
                                 const std::vector<std::string> &materials, double load, int ntypes,
                                 long *n)
{
  const double dx = 5.0e-4;
  Lammps l;
  auto c = plate_2d(60, 60, dx, 4 * dx, "s s p", ntypes);
  c.insert(c.end(), before.begin(), before.end());
  c.insert(c.end(), materials.begin(), materials.end());
  char buf[160];
  c.insert(c.end(),
           {"fix notch all peri/shale/crack segment -1e-3 15.25e-3 10e-3 15.25e-3",
            "region top block INF INF 59.5 INF INF INF", "group top region top",
            "region bot block INF INF INF 0.5 INF INF", "group bot region bot"});
  snprintf(buf, sizeof(buf), "fix ptop top peri/shale/load traction 0 %.17g 0 nofail yes", load);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "fix pbot bot peri/shale/load traction 0 %.17g 0 nofail yes", -load);
  c.emplace_back(buf);
  c.insert(c.end(), {"fix dt all peri/shale/timestep 0.8", "fix 1 all nve", "run 500"});
  l.cmds(c);
  auto *atom = l.lmp->atom;
  auto *fix = bonds_of(l);
  double sum = 0.0;
  long count = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    const double ddx = atom->x0[i][0] - 10e-3, ddy = atom->x0[i][1] - 15.25e-3;
    if (ddx < 2e-3 || fix->damage(i, true) < 0.35) continue;
    sum += std::fabs(ddy) / ddx;
    count++;
  }
  if (n) *n = count;
  return count ? sum / count : 0.0;
}

}    // namespace PeriShaleTest
