/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The time-step policy of pair peri/shale: its keywords (timestep_check,
   timestep_safety, timestep_estimate), the reference stable time steps
   (Silling and Askari's, the directional bound, the network limit), when
   they are computed, the check of the time step in use and fix
   peri/shale/timestep. The bond fix stores the values (and writes them to
   restart files) and communicates for the Lanczos iteration; the bond
   model gives the micro-modulus. The pair style owns one and tells it, at
   each run's setup, what it needs (Context); the policy reads no pair.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_TIMESTEP_H
#define LMP_PAIR_PERI_SHALE_TIMESTEP_H

#include "pointers.h"

#include <string>

namespace PeriShale {
class BondModel;
}

namespace LAMMPS_NS {

class FixPeriShaleBonds;

class PairPeriShaleTimestep : protected Pointers {
 public:
  explicit PairPeriShaleTimestep(class LAMMPS *lmp) : Pointers(lmp) {}

  // the check of the time step against the stable one
  enum { CHECK_NO, CHECK_WARN, CHECK_ERROR };
  // which estimate dt_crit is: Silling and Askari's, the directional
  // bound, or the limit of the bond network (Lanczos)
  enum { SILLING, DIRECTIONAL, NETWORK };
  int check = CHECK_WARN;
  double safety = 1.0;
  int estimate = SILLING;
  // the defaults (at every pair_style command)
  void reset()
  {
    check = CHECK_WARN;
    safety = 1.0;
    estimate = SILLING;
  }
  // a pair_style keyword of the policy: true when it was one (an error
  // naming the value when that is not valid)
  bool keyword(const std::string &key, const std::string &val);

  // what the policy needs from the pair style
  struct Context {
    FixPeriShaleBonds *bonds = nullptr;
    const PeriShale::BondModel *model = nullptr;
    double inv_thickness = 1.0;
    // contact: the largest contact distance (m; < 0 with contact off) and
    // the scale of a closed contact's radial stiffness (scale c0 / delta)
    double contact_reach = -1.0;
    double contact_scale = 0.0;
  };
  // at the setup of every run, after the bond fix has built or refreshed
  // the families and before the first force call: the reference time
  // steps (computed again when the families were just built or the
  // constants changed), the network limit when asked for, fix
  // peri/shale/timestep and the check
  void run_setup(const Context &c);
  // the stable time step of the estimate in use (s; 0 without families)
  double stable(const FixPeriShaleBonds *bonds) const;
  // Silling and Askari's or the directional estimate from the bonds intact
  // now (all ranks, collective)
  double family_timestep(const Context &c, bool directional) const;
  // the stability limit of velocity Verlet on the intact bonds now (all
  // ranks, collective; bitwise the same on any decomposition)
  double network_timestep(const Context &c, int *iterations = nullptr) const;

 private:
  void update_reference(const Context &c, bool force_new);
  void check_timestep(const Context &c);
};

}    // namespace LAMMPS_NS

#endif
