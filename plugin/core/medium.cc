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
constexpr YieldCoefficients kPoppyLoose = {0.254 * kNPerCm3, 0.0415 * kNPerCm3, 0.058 * kNPerCm3,
                                           0.3};
constexpr YieldCoefficients kPoppyClose = {0.464 * kNPerCm3, 0.0535 * kNPerCm3, 0.092 * kNPerCm3,
                                           0.3};
// The phi of Li 2013's "loosely" and "closely" packed states is not published: 0.58 and 0.62 are
// assumed (physics reference, section 3). Linear interpolation between them, and extrapolation to
// the densest natural packing 0.64, is a modelling choice: the seed paper only shows that alpha_p
// and alpha_d rise monotonically with phi over 0.58-0.64.
constexpr double kPhiLoose = 0.58;
constexpr double kPhiClose = 0.62;

// Li 2013 Table S2 rows, N/cm^3 (physics reference, section 3), in the order
// A00, A10, B11, B01, B-11, C11, C01, C-11, D10 [code: >= 4 codes citing Li 2013].
constexpr RftCoefficients kGenericRow = {0.206,  0.169, 0.212, 0.358, 0.055,
                                         -0.124, 0.253, 0.007, 0.088};
constexpr RftCoefficients kPoppyLooseRow = {0.051,  0.047, 0.053, 0.083, 0.020,
                                            -0.026, 0.057, 0.000, 0.025};
constexpr RftCoefficients kPoppyCloseRow = {0.094,  0.092, 0.092, 0.151, 0.035,
                                            -0.039, 0.086, 0.018, 0.046};

RftCoefficients Scaled(const RftCoefficients& c, double k) {
  return {c.a00 * k, c.a10 * k, c.b11 * k,  c.b01 * k, c.bm11 * k,
          c.c11 * k, c.c01 * k, c.cm11 * k, c.d10 * k};
}

// Bulk densities for the dynamic term. Poppy seeds: 638 kg/m^3, the density Agarwal et al. (Sci.
// Adv. 2021) use with lambda = 1 [paper]. Glass beads: grain density 2470 kg/m^3 [paper] times an
// assumed phi of 0.6. Plastic spheres (grain density ~1050 kg/m^3, assumed) and dry sand
// (1600 kg/m^3) are assumed.
constexpr double kPoppyDensity = 638;
constexpr double kGlassDensity = 2470 * 0.6;
constexpr double kPlasticDensity = 1050 * 0.6;
constexpr double kSandDensity = 1600;

std::vector<MediumPreset> MakePresets() {
  std::vector<MediumPreset> p;
  p.push_back({"poppy_seeds",
               "~1 mm poppy seeds, phi 0.58-0.64 (Li 2013 rows anchored at assumed phi 0.58/0.62)",
               true, 0.58, 0.64, kPhiLoose, kPhiClose, kPoppyLoose, kPoppyClose,
               Scaled(kPoppyLooseRow, kNPerCm3), Scaled(kPoppyCloseRow, kNPerCm3), kPoppyDensity});
  p.push_back({"poppy_seeds_loose", "loosely packed poppy seeds (Li 2013 row)", false, 0, 0, 0, 0,
               kPoppyLoose, kPoppyLoose, Scaled(kPoppyLooseRow, kNPerCm3),
               Scaled(kPoppyLooseRow, kNPerCm3), kPoppyDensity});
  p.push_back({"poppy_seeds_close", "closely packed poppy seeds (Li 2013 row)", false, 0, 0, 0, 0,
               kPoppyClose, kPoppyClose, Scaled(kPoppyCloseRow, kNPerCm3),
               Scaled(kPoppyCloseRow, kNPerCm3), kPoppyDensity});
  // zeta = 0.33 N/cm^3 for glass beads: Treers, Cao & Stuart, IEEE RA-L 6:1887 (2021).
  // Friction 0.27: the grain-intruder value commonly quoted for 3 mm glass DEM (unverified).
  const YieldCoefficients glass = FromZeta(0.33, 0.27);
  p.push_back({"glass_beads_3mm", "~3 mm glass beads (zeta 0.33 N/cm^3, Treers 2021)", false, 0, 0,
               0, 0, glass, glass, GenericRft(0.33e6), GenericRft(0.33e6), kGlassDensity});
  // zeta = 0.111 N/cm^3 for "plastic pellets": one third-party code; assumed for the 6 mm plastic
  // spheres of the sand-swimming robot (no published value found). Friction 0.3 assumed.
  const YieldCoefficients plastic = FromZeta(0.111, 0.3);
  p.push_back({"plastic_6mm", "6 mm plastic spheres (zeta 0.111 N/cm^3, assumed)", false, 0, 0, 0,
               0, plastic, plastic, GenericRft(0.111e6), GenericRft(0.111e6), kPlasticDensity});
  // Generic sand: Mojave sand, zeta = 2.02 N/cm^3 (Agarwal et al., J. Terramech. 85:1 (2019)).
  // Friction 0.4 assumed.
  const YieldCoefficients sand = FromZeta(2.02, 0.4);
  p.push_back({"sand_generic", "dry sand (Mojave sand, zeta 2.02 N/cm^3, Agarwal 2019)", false, 0,
               0, 0, 0, sand, sand, GenericRft(2.02e6), GenericRft(2.02e6), kSandDensity});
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

RftCoefficients GenericRft(double zeta) { return Scaled(kGenericRow, zeta); }

RftCoefficients RftCoefficientsAt(const MediumPreset& preset, double phi) {
  if (!preset.phi_dependent) return preset.rft_a;
  // Linear in phi between the loosely and closely packed rows: assumed, as for the yield
  // coefficients (the rows' phi are not published).
  const double t = (phi - preset.phi_a) / (preset.phi_b - preset.phi_a);
  const RftCoefficients& a = preset.rft_a;
  const RftCoefficients& b = preset.rft_b;
  const auto lerp = [t](double x, double y) { return x + t * (y - x); };
  return {lerp(a.a00, b.a00), lerp(a.a10, b.a10),   lerp(a.b11, b.b11),
          lerp(a.b01, b.b01), lerp(a.bm11, b.bm11), lerp(a.c11, b.c11),
          lerp(a.c01, b.c01), lerp(a.cm11, b.cm11), lerp(a.d10, b.d10)};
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
