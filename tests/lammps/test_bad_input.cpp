// Bad input to the PERI_SHALE commands: each case must stop with a LAMMPS
// error that names the command and the offending value, never crash or hang.

#include "lammps_test_env.h"

#include "exceptions.h"
#include "force.h"
#include "pair.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 5.0e-4;

std::vector<std::string> plate(int ntypes = 1, const std::string &extra = "")
{
  return plate_2d(10, 10, DX, 4 * DX, "s s p", ntypes, extra);
}

std::string write_file(const std::string &name, const std::string &text)
{
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream out(path);
  out << text;
  return path;
}

const char *HEADER = "# DATE: 2026-12-12 UNITS: si CONTRIBUTOR: test CITATION: none\n";
}    // namespace

TEST(BadInput, WrongAtomStyle)
{
  expect_error({"units si", "dimension 2", "boundary s s p", "atom_style atomic",
                "atom_modify map array", "lattice sq 0.0005", "region box block 0 5 0 5 -0.5 0.5",
                "create_box 1 box", "create_atoms 1 box", "mass 1 1.0",
                "pair_style peri/shale 0.002", "pair_coeff * * " + potential_file() + " longmaxi"},
               "run 0", {"peri/shale", "atom style peri", "atomic"});
}

TEST(BadInput, MissingAtomMap)
{
  expect_error({"units si", "dimension 2", "boundary s s p", "atom_style peri", "lattice sq 0.0005",
                "region box block 0 5 0 5 -0.5 0.5", "create_box 1 box", "create_atoms 1 box",
                "set group all density 2550", "set group all volume 1.25e-10",
                "pair_style peri/shale 0.002", "pair_coeff * * " + potential_file() + " longmaxi"},
               "run 0", {"peri/shale", "atom_modify map array"});
}

TEST(BadInput, Horizon)
{
  auto c = plate();
  c.pop_back();
  expect_error(c, "pair_style peri/shale -0.002", {"peri/shale", "horizon", "-0.002"});
  expect_error(c, "pair_style peri/shale 0", {"peri/shale", "horizon", "0"});
  expect_error(c, "pair_style peri/shale", {"peri/shale"});
  expect_error(c, "pair_style peri/shale abc", {"abc"});
  // metres for millimetres: a horizon longer than the 5 mm plate is named
  // with the box, not left to LAMMPS's neighbor bins
  auto d = plate();
  d.pop_back();
  d.emplace_back("pair_style peri/shale 2");
  d.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  expect_error(d, "run 0", {"peri/shale", "horizon 2 m", "0.002 for 2 mm"});
}

TEST(BadInput, Keywords)
{
  auto c = plate();
  c.pop_back();
  expect_error(c, "pair_style peri/shale 0.002 model 2d", {"peri/shale", "model", "2d"});
  expect_error(c, "pair_style peri/shale 0.002 model 3d", {"peri/shale", "3d", "dimension is 2"});
  expect_error(c, "pair_style peri/shale 0.002 interlayer mean",
               {"peri/shale", "interlayer", "mean"});
  expect_error(c, "pair_style peri/shale 0.002 thickness -1", {"peri/shale", "thickness", "-1"});
  expect_error(c, "pair_style peri/shale 0.002 colour red", {"peri/shale", "colour"});
  expect_error(c, "pair_style peri/shale 0.002 model", {"peri/shale"});
}

TEST(BadInput, ExplicitCoefficients)
{
  auto c = plate(2);
  expect_error(c, "pair_coeff 1 1 E -8.58e9 KIC 0.99e6", {"pair_coeff peri/shale", "E", "-8"});
  expect_error(c, "pair_coeff 1 1 E 0 G0 30", {"pair_coeff peri/shale", "E must be > 0"});
  expect_error(c, "pair_coeff 1 1 E 8.58e9 G0 -30", {"pair_coeff peri/shale", "G0", "-30"});
  expect_error(c, "pair_coeff 1 1 E 8.58e9 KIC 0", {"pair_coeff peri/shale", "KIC"});
  expect_error(c, "pair_coeff 1 1 E 8.58e9", {"pair_coeff peri/shale", "G0", "KIC"});
  // (nu is the state-based model's keyword now: its values in (-1, 0.5))
  expect_error(c, "pair_coeff 1 1 E 8.58e9 G0 30 nu 0.7", {"pair_coeff peri/shale", "nu", "0.7"});
  expect_error(c, "pair_coeff 1 1 E 8.58e9 G0 30 poisson 0.3",
               {"pair_coeff peri/shale", "poisson"});
  expect_error(c, "pair_coeff 1 2 E 8.58e9 G0 30", {"pair_coeff peri/shale", "per type", "1 2"});
  expect_error(c, "pair_coeff 3 3 E 8.58e9 G0 30", {"3"});
  // a type left without material: named
  c.emplace_back("pair_coeff 1 1 E 8.58e9 G0 30");
  expect_error(c, "run 0", {"peri/shale", "type 2 has no material", "pair_coeff 2 2", "NULL"});
}

TEST(BadInput, MaterialFile)
{
  auto c = plate(2);
  const std::string pot = potential_file();
  expect_error(c, "pair_coeff * * " + pot + " longmaxi",
               {"pair_coeff peri/shale", "1 material names for 2 atom types"});
  expect_error(c, "pair_coeff * * " + pot + " longmaxi granite",
               {"pair_coeff peri/shale", "granite", "type 2", "longmaxi"});
  expect_error(c, "pair_coeff 1 1 " + pot + " longmaxi", {"pair_coeff peri/shale", "* *"});
  expect_error(c, "pair_coeff * * /no/such/file.peri_shale longmaxi longmaxi",
               {"/no/such/file.peri_shale"});

  const std::string metal = write_file(
      "metal.peri_shale", "# DATE: 2026-12-12 UNITS: metal CONTRIBUTOR: test\nrock 1e9 G0 1\n");
  expect_error(c, "pair_coeff * * " + metal + " rock rock", {"metal", "units si"});
  const std::string nounits = write_file("nounits.peri_shale", "# just a comment\nrock 1e9 G0 1\n");
  expect_error(c, "pair_coeff * * " + nounits + " rock rock", {"UNITS: si"});

  struct Case {
    const char *line;
    const char *needle;
  } cases[] = {
      {"rock 1e9 G0", "expected 'name E G0|KIC value [density] [strength value]"},
      {"rock 1e9x G0 1", "1e9x"},
      {"rock -1e9 G0 1", "E must be > 0"},
      {"rock 1e9 G1 1", "G1"},
      {"rock 1e9 G0 0", "G0 must be > 0"},
      {"rock 1e9 KIC -1e6", "KIC must be > 0"},
      {"rock 1e9 G0 1 -2500", "density"},
      {"rock 1e9 G0 1 2500 extra", "6 words"},
      {"rock 1e9 G0 1 2500 strength -3e6", "strength of rock must be > 0 (Pa), got '-3e6'"},
      {"rock 1e9 G0 1 strength 3e6x", "3e6x"},
      {"rock 1e9 G0 1 2500 strength", "strength"},
  };
  int n = 0;
  for (const auto &k : cases) {
    const std::string f = write_file("bad" + std::to_string(n++) + ".peri_shale",
                                     std::string(HEADER) + "good 1e9 G0 1\n" + k.line + "\n");
    expect_error(c, "pair_coeff * * " + f + " good good",
                 {"pair_coeff peri/shale", "entry 2", k.needle});
  }
  const std::string dup =
      write_file("dup.peri_shale", std::string(HEADER) + "rock 1e9 G0 1\nrock 2e9 G0 1\n");
  expect_error(c, "pair_coeff * * " + dup + " rock rock", {"rock", "defined twice"});
}

TEST(BadInput, ComputesNeedThePair)
{
  auto c = plate();
  c.pop_back();
  c.emplace_back("pair_style peri/pmb");
  c.emplace_back("pair_coeff * * 1e20 0.002 0.001 0.25");
  c.emplace_back("compute d all peri/shale/damage/atom");
  c.emplace_back("compute e all peri/shale/energy");
  c.emplace_back("thermo_style custom step c_e");
  expect_error(c, "run 0", {"peri/shale"});
  auto d = plate();
  expect_error(d, "compute e all peri/shale/energy bogus", {"peri/shale/energy", "bogus"});
  expect_error(d, "compute b all peri/shale/bonds extra", {"peri/shale/bonds"});
}

// Randomised corruption of the package's material file, read by pair_coeff
// (fixed seed, 200 files): every file is either accepted, with positive
// finite constants, or rejected with a LAMMPS error; never a crash or hang.
TEST(BadInput, RandomisedMaterialFiles)
{
  std::ifstream in(potential_file());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string original = ss.str();
  unsigned long long state = 4242ULL;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<unsigned>(state >> 33);
  };
  int accepted = 0, rejected = 0;
  for (int n = 0; n < 200; n++) {
    std::string text = original;
    const int edits = 1 + next() % 6;
    for (int e = 0; e < edits; e++) {
      const std::size_t pos = next() % text.size();
      switch (next() % 4) {
        case 0:
          text[pos] = static_cast<char>(32 + next() % 95);
          break;
        case 1:
          text.erase(pos, 1 + next() % 8);
          break;
        case 2:
          text.insert(pos, 1, "0123456789.eE-+ \n#G"[next() % 19]);
          break;
        default:
          text.resize(pos);    // truncated file
      }
      if (text.empty()) text = "\n";
    }
    const std::string path = write_file("fuzz.peri_shale", text);
    Lammps l;
    l.cmds(plate(1));
    try {
      l.cmd("pair_coeff * * " + path + " longmaxi");
      int dim = 0;
      l.cmd("run 0");
      auto **c0 = static_cast<double **>(l.lmp->force->pair->extract("c0", dim));
      auto **sc = static_cast<double **>(l.lmp->force->pair->extract("sc", dim));
      ASSERT_TRUE(std::isfinite(c0[1][1]) && c0[1][1] > 0.0);
      ASSERT_TRUE(std::isfinite(sc[1][1]) && sc[1][1] > 0.0);
      accepted++;
    } catch (LAMMPS_NS::LAMMPSException &) {
      rejected++;
    }
  }
  EXPECT_GT(accepted, 5);
  EXPECT_GT(rejected, 50);
}

// The catalogue: malformed input to every command of the package, one row
// each, run on the same small plate (pair style and material defined where
// the command needs them). Every row must stop with an error that names the
// command (or its style) and the offending word.
TEST(BadInput, Catalogue)
{
  struct Row {
    int stage;    // 0: box only, 1: + pair_style, 2: + pair_coeff, 3: + a run
    std::string command;
    std::vector<std::string> needles;
  };
  const std::string pot = potential_file();
  const std::vector<Row> rows = {
      {0, "pair_style peri/shale -1", {"peri/shale", "horizon", "-1"}},
      {0, "pair_style peri/shale 0.002 model membrane", {"peri/shale", "membrane"}},
      {0, "pair_style peri/shale 0.002 interlayer avg", {"peri/shale", "avg"}},
      {0, "pair_style peri/shale 0.002 thickness 0", {"peri/shale", "thickness", "0"}},
      {0, "pair_style peri/shale 0.002 timestep_check maybe", {"timestep_check", "maybe"}},
      {0, "pair_style peri/shale 0.002 timestep_safety -2", {"timestep_safety", "-2"}},
      {0, "pair_style peri/shale 0.002 contact sometimes", {"sometimes"}},
      {0, "pair_style peri/shale 0.002 contact_scale 0", {"contact_scale", "0"}},
      {0, "pair_style peri/shale 0.002 model 3d", {"peri/shale", "3d"}},
      {0, "pair_style peri/shale 0.002 timestep_estimate exact", {"timestep_estimate", "exact"}},
      {0, "pair_style peri/shale 0.002 runaway -1", {"runaway", "-1"}},
      {0, "pair_style peri/shale 0.002 check_units maybe", {"maybe"}},
      {0, "pair_style peri/shale 0.002 blocks often", {"often"}},
      {1, "pair_coeff * * " + pot, {"pair_coeff peri/shale", "0 material names"}},
      {1, "pair_coeff * * " + pot + " basalt", {"pair_coeff peri/shale", "basalt"}},
      {1, "pair_coeff * * nosuch.peri_shale longmaxi", {"pair_coeff peri/shale", "nosuch"}},
      {1, "pair_coeff 1 1 E 1e9 G0 -5", {"pair_coeff peri/shale", "G0", "-5"}},
      {1, "pair_coeff 1 1 E abc G0 5", {"abc"}},
      {1, "pair_coeff 1 1 E 1e9 KIC -1", {"pair_coeff peri/shale", "KIC", "-1"}},
      {1, "pair_coeff 1 1 E 1e9 G0 5 density -3", {"pair_coeff peri/shale", "density"}},
      {1, "pair_coeff 1 1 interface G0 5", {"interface", "two different types"}},
      {1, "pair_coeff * * interface G0 -1", {"interface", "G0", "-1"}},
      {1, "pair_coeff * * interface E 1e9", {"interface", "needs G0"}},
      {1, "pair_coeff * * interface KIC 1e6", {"interface", "KIC"}},
      {1, "pair_coeff * * interface G0", {"interface"}},
      {2, "fix c all peri/shale/crack", {"peri/shale/crack"}},
      {2, "fix c all peri/shale/crack segment 0 0 0 0", {"peri/shale/crack", "zero length"}},
      {2, "fix c all peri/shale/crack polygon 4 0 0 0 1 0 0 1 1 0 0 1 0", {"polygon", "3d"}},
      {2, "fix c all peri/shale/crack segment 0 0 1 1 wiggle 2", {"peri/shale/crack", "wiggle"}},
      {2, "fix l all peri/shale/load traction 1 2", {"peri/shale/load"}},
      {2, "fix l all peri/shale/load pressure 1e6 middle", {"peri/shale/load", "middle"}},
      {2, "fix l all peri/shale/load traction 0 1 0 start", {"peri/shale/load", "start"}},
      {2, "fix l all peri/shale/load traction 0 1 0 ramp -3", {"ramp", "-3"}},
      {2, "fix l all peri/shale/load traction 0 1 0 layer -1", {"layer", "-1"}},
      {2, "fix l all peri/shale/load traction 0 1 0 nofail perhaps", {"perhaps"}},
      {2, "fix t all peri/shale/timestep", {"peri/shale/timestep"}},
      {2, "fix t all peri/shale/timestep 0", {"peri/shale/timestep", "0"}},
      {2, "fix b all PERI_SHALE_BONDS extra", {"PERI_SHALE_BONDS", "internal"}},
      {2, "compute d all peri/shale/damage/atom 1", {"peri/shale/damage/atom"}},
      {2, "compute b all peri/shale/bonds 2", {"peri/shale/bonds"}},
      {2, "compute k all peri/shale/broken/local 1", {"peri/shale/broken/local", "no arguments"}},
      {2, "compute e all peri/shale/energy work", {"peri/shale/energy"}},
      {2, "compute t all peri/shale/crack/tips threshold 1.5", {"crack/tips", "threshold", "1.5"}},
      {2, "compute t all peri/shale/crack/tips link 0", {"crack/tips", "link", "0"}},
      {2, "compute t all peri/shale/crack/tips max 0", {"crack/tips", "max", "0"}},
      {2, "compute t all peri/shale/crack/tips branch -1", {"crack/tips", "branch", "-1"}},
      {2, "compute t all peri/shale/crack/tips spur 0", {"crack/tips", "spur", "0"}},
      {2, "compute t all peri/shale/crack/tips track -2", {"crack/tips", "track", "-2"}},
      {2, "compute t all peri/shale/crack/tips window -1e-6", {"crack/tips", "window", "-1e-6"}},
      {2, "compute t all peri/shale/crack/tips maxtips 1", {"crack/tips", "maxtips", "1"}},
      {2, "compute t all peri/shale/crack/tips speed 1", {"crack/tips", "speed", "window"}},
      {2, "compute s all peri/shale/strain/atom x", {"peri/shale/strain/atom"}},
      {3,
       "fix c all peri/shale/crack segment 0 0 0.001 0.001",
       {"peri/shale/crack", "already exist"}},
  };
  ASSERT_GE(rows.size(), 25u);
  for (const auto &row : rows) {
    auto c = plate();
    c.pop_back();    // plate() ends with pair_style
    if (row.stage >= 1) c.emplace_back("pair_style peri/shale 0.002");
    if (row.stage >= 2) c.emplace_back("pair_coeff * * " + pot + " longmaxi");
    if (row.stage >= 3) {
      c.emplace_back("fix 1 all nve");
      c.emplace_back("run 0");
    }
    expect_error(c, row.command, row.needles);
  }
}

// The blocks' memory allowance from the environment: a value that is not a
// number of GB >= 0 stops the run naming it (it was silently ignored).
TEST(BadInput, BlocksMemoryEnvironment)
{
  for (const char *bad : {"lots", "-2", "8GB"}) {
    setenv("PERI_SHALE_BLOCKS_MEMORY", bad, 1);
    auto c = plate();
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    c.emplace_back("fix 1 all nve");
    c.emplace_back("timestep 1e-8");
    expect_error(c, "run 0", {"PERI_SHALE_BLOCKS_MEMORY", bad, "GB"});
  }
  unsetenv("PERI_SHALE_BLOCKS_MEMORY");
}

// In 2d the bond loop leaves z out: a particle moved off the plane z = 0
// (set atom ... z) is an error naming it, not a silently wrong force.
TEST(BadInput, ParticleOffThePlaneIn2d)
{
  auto c = plate();
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  c.emplace_back("set atom 5 z 1.0e-4");
  c.emplace_back("fix 1 all nve");
  expect_error(c, "run 0", {"peri/shale", "particle 5", "z != 0", "2d"});
}
