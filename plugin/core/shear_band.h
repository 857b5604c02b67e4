// Drag oscillations above the critical packing (dilatancy): a shear band per intruder.
//
// Gravish, Umbanhowar & Goldman, PRL 105:128301 (2010) drag a plate through glass beads: below
// the critical volume fraction phi_c (0.605 there) the force is smooth; above it, the force
// oscillates periodically with an amplitude that grows with phi, because dilatant grains form a
// shear band in front of the plate that loads and then fails (physics reference, section 10). The
// paper's period and amplitude numbers were not recovered, so both laws here are assumptions and
// keys of the plugin:
//   amplitude  A = min(max_amplitude, amplitude_gain (phi - phi_c)) above phi_c, 0 at or below;
//   period     a displacement of period_per_depth times the intruder's depth (the band's spacing
//              scales with the depth [assumed, physics reference section 10]).
// State per intruder: the band's loading u in [0, 1), advanced by the intruder's travel through
// the grains over the current period. The force is the memoryless force times
//   f(u) = 1 + A (2 u - 1),
// a sawtooth that builds linearly from (1 - A) to (1 + A) as the band loads and drops back when
// it fails; f averages exactly 1 over a period, so the mean force is the smooth law's.

#ifndef TERRADYN_PLUGIN_CORE_SHEAR_BAND_H_
#define TERRADYN_PLUGIN_CORE_SHEAR_BAND_H_

namespace terradyn {

// Defaults: phi_c 0.605, glass beads (Gravish 2010); the others [assumed], see above and
// plugin/granular/memory_config.h (the plugin sets every field).
struct ShearBandParams {
  double phi = 0;               // the medium's volume fraction
  double phi_c = 0.605;         // onset of dilatancy
  double amplitude_gain = 20;   // A per unit phi - phi_c
  double max_amplitude = 0.9;   // A never exceeds this, so the force stays positive [assumed]
  double period_per_depth = 1;  // the period's displacement over the intruder's depth
};

class ShearBand {
 public:
  static constexpr int kStatePerBody = 1;  // u

  explicit ShearBand(const ShearBandParams& params);

  // The oscillation's relative amplitude A (0 at or below phi_c).
  double amplitude() const { return amplitude_; }
  const ShearBandParams& params() const { return p_; }

  void Reset(double* state) const { state[0] = 0; }
  // The force factor f(u) (1 when A = 0).
  double Factor(const double* state) const { return 1 + amplitude_ * (2 * state[0] - 1); }
  // The intruder moved `travel` (m) through the grains at depth `depth` (m, its deepest point);
  // nothing happens out of the grains (depth <= 0) or below phi_c.
  void Advance(double* state, double travel, double depth) const;

 private:
  ShearBandParams p_;
  double amplitude_;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_SHEAR_BAND_H_
