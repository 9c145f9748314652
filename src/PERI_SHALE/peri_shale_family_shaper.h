/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_FAMILY_SHAPER_H
#define LMP_PERI_SHALE_FAMILY_SHAPER_H

namespace LAMMPS_NS {

// A fix that shapes the bond families: a pre-crack (fix peri/shale/crack)
// decides which bonds are created at the first run, a no-fail zone (fix
// peri/shale/load ... nofail yes) which particles' bonds never break. The
// bond fix finds every such fix among all fixes, in the order they were
// defined, and reads it through this interface only, so it depends on no
// fix style; a new way to shape families implements what it needs of it.
class PeriShaleFamilyShaper {
 public:
  // (noexcept(false) as LAMMPS's Fix destructor, which the fixes also override)
  virtual ~PeriShaleFamilyShaper() noexcept(false) = default;

  // ---- pre-cracks: bonds that are not created ----
  // whether this fix cuts bonds at all (the bond fix counts and logs the
  // bonds each cutting fix removed)
  virtual bool cuts_bonds() const { return false; }
  // does it cut the bond from p to q (reference positions)?
  virtual bool cuts(const double * /*p*/, const double * /*q*/) const { return false; }
  // do the bonds it cuts count as broken in the damage?
  virtual bool counts_in_damage() const { return false; }
  // are the bonds it cuts created as broken entries (which a fluid can
  // fill: fix peri/shale/fluid), rather than not created?
  virtual bool keeps_cut_bonds() const { return false; }
  // does the point p (a reference position) lie on one of its cracks? Its
  // bonds then cross no crack and stay (the bond fix warns)
  virtual bool touches(const double * /*p*/) const { return false; }
  // does an end of one of its cracks lie on the bond from p to q (within
  // round-off)? Whether such a bond is cut is then round-off's choice (the
  // bond fix counts them and warns)
  virtual bool end_on_bond(const double * /*p*/, const double * /*q*/) const { return false; }
  // the fix's ID, for the log
  virtual const char *shaper_id() const = 0;

  // ---- no-fail zones: particles whose bonds never break ----
  // called at every setup once the families exist: mark the zone from the
  // reference families if it is not marked yet (it is fixed from then on)
  virtual void mark_zone(class FixPeriShaleBonds * /*bonds*/) {}
  // per local atom: 1 inside the zone; nullptr when there is no zone
  virtual const int *zone_flags() const { return nullptr; }
};

}    // namespace LAMMPS_NS

#endif
