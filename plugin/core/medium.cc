#include "plugin/core/medium.h"

namespace terradyn {
namespace {

constexpr double kNPerCm3 = 1e6;  // N/cm^3 -> N/m^3

// Coefficients from a Li 2013 generic scale factor zeta (N/cm^3). With the generic set
// (Li, Zhang & Goldman, Science 339:1408 (2013), Table S2):
//   alpha_z(0, 90 deg) = 1.000        -> alpha_p = zeta                     [derived]
//   alpha_x(90 deg, 0) = 0.370        -> alpha_d = 0.370 / 2 zeta = 0.185 zeta  [derived]
//   alpha_z(0, -90 deg) = -0.250      -> alpha_up = 0.250 zeta              [derived]
YieldCoefficients FromZeta(double zeta_n_per_cm3, double friction) {
  return {zeta_n_per_cm3 * kNPerCm3, 0.185 * zeta_n_per_cm3 * kNPerCm3,
          0.250 * zeta_n_per_cm3 * kNPerCm3, friction};
}

// Poppy seeds, from Li 2013's own fitted rows (Table S2), N/cm^3 [derived]:
//   loosely packed: alpha_z(0,90) = .051+.047+.083+.053+.020 = 0.254; alpha_x(90,0)/2 =
//     (.057+.026-.000)/2 = 0.0415; -alpha_z(0,-90) = -(.051+.047-.083-.053-.020) = 0.058.
//   closely packed: 0.094+.092+.151+.092+.035 = 0.464; (.086+.039-.018)/2 = 0.0535;
//     -(.094+.092-.151-.092-.035) = 0.092.
// Friction 0.3 between poppy seeds and an intruder is assumed (no measured value found).
constexpr YieldCoefficients kPoppyLoose = {0.254 * kNPerCm3, 0.0415 * kNPerCm3,
                                           0.058 * kNPerCm3, 0.3};
constexpr YieldCoefficients kPoppyClose = {0.464 * kNPerCm3, 0.0535 * kNPerCm3,
                                           0.092 * kNPerCm3, 0.3};
// The phi of Li 2013's "loosely" and "closely" packed states is not published: 0.58 and 0.62 are
// assumed (physics reference, section 3). Linear interpolation between them, and extrapolation to
// the densest natural packing 0.64, is a modelling choice: the seed paper only shows that alpha_p
// and alpha_d rise monotonically with phi over 0.58-0.64.
constexpr double kPhiLoose = 0.58;
constexpr double kPhiClose = 0.62;

std::vector<MediumPreset> MakePresets() {
  std::vector<MediumPreset> p;
  p.push_back({"poppy_seeds",
               "~1 mm poppy seeds, phi 0.58-0.64 (Li 2013 rows anchored at assumed phi 0.58/0.62)",
               true, 0.58, 0.64, kPhiLoose, kPhiClose, kPoppyLoose, kPoppyClose});
  p.push_back({"poppy_seeds_loose", "loosely packed poppy seeds (Li 2013 row)", false, 0, 0, 0, 0,
               kPoppyLoose, kPoppyLoose});
  p.push_back({"poppy_seeds_close", "closely packed poppy seeds (Li 2013 row)", false, 0, 0, 0, 0,
               kPoppyClose, kPoppyClose});
  // zeta = 0.33 N/cm^3 for glass beads: Treers, Cao & Stuart, IEEE RA-L 6:1887 (2021).
  // Friction 0.27: the grain-intruder value commonly quoted for 3 mm glass DEM (unverified).
  const YieldCoefficients glass = FromZeta(0.33, 0.27);
  p.push_back({"glass_beads_3mm", "~3 mm glass beads (zeta 0.33 N/cm^3, Treers 2021)", false, 0,
               0, 0, 0, glass, glass});
  // zeta = 0.111 N/cm^3 for "plastic pellets": one third-party code; assumed for the 6 mm plastic
  // spheres of the sand-swimming robot (no published value found). Friction 0.3 assumed.
  const YieldCoefficients plastic = FromZeta(0.111, 0.3);
  p.push_back({"plastic_6mm", "6 mm plastic spheres (zeta 0.111 N/cm^3, assumed)", false, 0, 0, 0,
               0, plastic, plastic});
  // Generic sand: Mojave sand, zeta = 2.02 N/cm^3 (Agarwal et al., J. Terramech. 85:1 (2019)).
  // Friction 0.4 assumed.
  const YieldCoefficients sand = FromZeta(2.02, 0.4);
  p.push_back({"sand_generic", "dry sand (Mojave sand, zeta 2.02 N/cm^3, Agarwal 2019)", false, 0,
               0, 0, 0, sand, sand});
  return p;
}

}  // namespace

const std::vector<MediumPreset>& MediumPresets() {
  static const std::vector<MediumPreset> presets = MakePresets();
  return presets;
}

const MediumPreset* FindMediumPreset(const std::string& name) {
  for (const MediumPreset& p : MediumPresets()) {
    if (name == p.name) return &p;
  }
  return nullptr;
}

std::string MediumPresetNames() {
  std::string names;
  for (const MediumPreset& p : MediumPresets()) {
    if (!names.empty()) names += ", ";
    names += p.name;
  }
  return names;
}

YieldCoefficients YieldCoefficientsAt(const MediumPreset& preset, double phi) {
  if (!preset.phi_dependent) return preset.at_a;
  const double t = (phi - preset.phi_a) / (preset.phi_b - preset.phi_a);
  const auto lerp = [t](double a, double b) { return a + t * (b - a); };
  return {lerp(preset.at_a.alpha_p, preset.at_b.alpha_p),
          lerp(preset.at_a.alpha_d, preset.at_b.alpha_d),
          lerp(preset.at_a.alpha_up, preset.at_b.alpha_up),
          lerp(preset.at_a.friction, preset.at_b.friction)};
}

}  // namespace terradyn
