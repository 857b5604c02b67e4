// Granular media: named presets and the per-depth yield coefficients of the depth-hydrostatic
// yield model (seed paper, Fig. 1). Every number is in SI (N/m^3; 1 N/cm^3 = 1e6 N/m^3) and cites
// its source in medium.cc.

#ifndef TERRADYN_PLUGIN_CORE_MEDIUM_H_
#define TERRADYN_PLUGIN_CORE_MEDIUM_H_

#include <string>
#include <vector>

namespace terradyn {

// Stress per depth for the three directions the yield model distinguishes, plus the
// intruder-grain friction of its tangential (Coulomb-like) part.
struct YieldCoefficients {
  double alpha_p = 0;   // N/m^3: horizontal plate pushed down, F_p = alpha_p A z
  double alpha_d = 0;   // N/m^3: vertical plate dragged horizontally, F_d = alpha_d w z^2
  double alpha_up = 0;  // N/m^3: horizontal plate pulled up (extraction), per area and depth
  double friction = 0;  // intruder-grain friction coefficient, dimensionless
};

// Li, Zhang & Goldman (2013) Fourier coefficients of alpha_x, alpha_z (physics reference,
// section 3), in N/m^3: either the generic set times a medium's scale factor zeta, or a medium's
// own fitted row.
struct RftCoefficients {
  double a00, a10, b11, b01, bm11, c11, c01, cm11, d10;
};

// The generic set times zeta (N/m^3).
RftCoefficients GenericRft(double zeta);

// A medium preset. Presets whose coefficients vary with the volume fraction phi interpolate
// linearly between two anchors and accept phi in [phi_min, phi_max]; the others have one state.
struct MediumPreset {
  const char* name;
  const char* description;
  bool phi_dependent;
  double phi_min, phi_max;  // accepted phi (phi_dependent only)
  double phi_a, phi_b;      // phi of the two anchors (phi_dependent only)
  YieldCoefficients at_a, at_b;
  RftCoefficients rft_a, rft_b;  // the RFT coefficients at the two anchors
  double bulk_density;           // kg/m^3, for the dynamic (inertial) term
};

// The preset with this name, or nullptr.
const MediumPreset* FindMediumPreset(const std::string& name);

// All presets, in a stable order.
const std::vector<MediumPreset>& MediumPresets();

// "a, b, c": the names of all presets, for error messages.
std::string MediumPresetNames();

// Coefficients of a preset at volume fraction phi (ignored unless the preset is phi_dependent;
// the caller checks the range). Linear in phi through the two anchors.
YieldCoefficients YieldCoefficientsAt(const MediumPreset& preset, double phi);

// RFT coefficients of a preset at phi (linear in phi through the anchors, like the yield ones).
RftCoefficients RftCoefficientsAt(const MediumPreset& preset, double phi);

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_CORE_MEDIUM_H_
