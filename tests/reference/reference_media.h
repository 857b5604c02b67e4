// The plugin's medium presets as parameters of the reference evaluator (reference_laws.h), and
// each (model, preset) pair's plugin law, for the cross-checks (reference_test.cc) and the golden
// tables (golden_main.cc, tests/golden/README.md). The coefficients come from plugin/core/medium.h
// (data, not a law); how each model reads them is the plugin's (plugin/granular/force_model.cc):
// rft3d's xi_n = alpha_p / 0.875 and mu_s = the yield friction.

#ifndef TERRADYN_TESTS_REFERENCE_REFERENCE_MEDIA_H_
#define TERRADYN_TESTS_REFERENCE_REFERENCE_MEDIA_H_

#include <memory>
#include <string>
#include <vector>

#include "plugin/core/force_law.h"
#include "tests/reference/reference_laws.h"

namespace reference {

enum class Model { kYield, kRft, kRft3d };
inline constexpr Model kModels[] = {Model::kYield, Model::kRft, Model::kRft3d};
const char* ModelName(Model model);

// The plugin's default regularization speed (plugin/granular/granular.h), m/s.
inline constexpr double kRegularizationSpeed = 1e-3;

struct Medium {
  std::string name;
  double phi;  // the volume fraction used (phi-dependent presets only; 0 otherwise)
  YieldParams yield;
  LiParams li;
  double xi_n, mu_s;  // rft3d
  double density;     // bulk density for the dynamic term, kg/m^3
};

// Every preset of the plugin, phi-dependent ones at the middle of their two anchors.
const std::vector<Medium>& Media();

// The reference's full traction (N/m^2): the model's quasi-static traction at `depth` for the
// unit normal n and unit direction u, with the onset at `speed` and the dynamic term with
// `lambda` (yield: no dynamic term; lambda must be 0).
Vector3d ReferenceTraction(Model model, const Medium& medium, const Vector3d& n, const Vector3d& u,
                           double depth, double speed, double lambda);

// The plugin's law for the pair, with the dynamic term's lambda (0: off).
std::unique_ptr<terradyn::ForceLaw> PluginLaw(Model model, const Medium& medium, double lambda);

// The tolerance the plugin meets against the reference: 1e-9 of |t| plus, for rft, the error of
// its tables of Treers' weights (at most 5e-7, tests/core/rft_law_test.cc) times the stress
// scale alpha_p d, and 1e-12 alpha_p d (whose relative part would be meaningless where the
// traction cancels to zero). See tests/golden/README.md.
double Tolerance(Model model, const Medium& medium, const Vector3d& t, double depth);

}  // namespace reference

#endif  // TERRADYN_TESTS_REFERENCE_REFERENCE_MEDIA_H_
