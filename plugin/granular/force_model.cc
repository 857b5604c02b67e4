#include "plugin/granular/force_model.h"

#include <limits>
#include <sstream>

#include "plugin/core/medium.h"
#include "plugin/core/rft3d_law.h"
#include "plugin/core/rft_law.h"
#include "plugin/core/yield_law.h"

namespace terradyn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Model {
  const char* name;
  std::vector<const char*> keys;
};

const std::vector<Model>& Models() {
  static const std::vector<Model> models = {
      {"yield", {"alpha_p", "alpha_d", "alpha_up", "friction"}},
      {"rft", {"zeta", "dynamic_lambda", "density"}},
      {"rft3d", {"friction", "critical_density", "internal_friction", "dynamic_lambda", "density"}},
  };
  return models;
}

std::string Join(const std::vector<const char*>& items) {
  std::string s;
  for (const char* item : items) s += (s.empty() ? "" : ", ") + std::string(item);
  return s;
}

std::string Format(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

const char* kStress = "a stress per depth > 0 in N/m^3 (1 N/cm^3 = 1e6 N/m^3)";

bool ReadMedium(ConfigReader* r, const MediumPreset** preset, double* phi) {
  const std::string medium = r->Text("medium");
  const std::string presets = MediumPresetNames();
  if (medium.empty()) return r->Fail("medium", "", "one of " + presets, "missing");
  *preset = FindMediumPreset(medium);
  if (!*preset) return r->Fail("medium", medium, "one of " + presets, "not a preset");
  *phi = 0;
  if ((*preset)->phi_dependent) {
    const std::string accepted = "a volume fraction in [" + Format((*preset)->phi_min) + ", " +
                                 Format((*preset)->phi_max) + "] for medium '" + medium + "'";
    if (!r->Has("phi")) return r->Fail("phi", "", accepted, "missing");
    return r->Number("phi", 0, (*preset)->phi_min, (*preset)->phi_max, false, accepted.c_str(),
                     phi);
  }
  if (r->Has("phi")) {
    std::string dependent;
    for (const MediumPreset& p : MediumPresets()) {
      if (p.phi_dependent) dependent += (dependent.empty() ? "" : ", ") + std::string(p.name);
    }
    return r->Fail(
        "phi", r->Text("phi"),
        "no phi for medium '" + medium + "' (one packing state); media with phi: " + dependent,
        "not used");
  }
  return true;
}

// The dynamic term's keys (rft, rft3d): density only means something when lambda > 0.
bool ReadDynamic(ConfigReader* r, const MediumPreset& preset, DynamicTerm* dynamic) {
  if (!r->Number("dynamic_lambda", 0, 0, kInf, false, "a number >= 0 (0: off)", &dynamic->lambda) ||
      !r->Number("density", preset.bulk_density, 0, kInf, true, "a bulk density > 0 in kg/m^3",
                 &dynamic->density)) {
    return false;
  }
  if (dynamic->lambda == 0 && r->Has("density")) {
    return r->Fail("density", r->Text("density"), "density only with dynamic_lambda > 0",
                   "not used");
  }
  return true;
}

}  // namespace

const std::vector<const char*>& CommonKeys() {
  static const std::vector<const char*> keys = {"model",
                                                "medium",
                                                "phi",
                                                "surface",
                                                "geoms",
                                                "bodies",
                                                "element_size",
                                                "regularization_speed",
                                                "static_support",
                                                "passivity",
                                                "yield_displacement"};
  return keys;
}

const std::vector<const char*>& ModelKeys() {
  static const std::vector<const char*> keys = [] {
    std::vector<const char*> all;
    for (const Model& m : Models()) {
      for (const char* k : m.keys) {
        bool seen = false;
        for (const char* a : all) seen = seen || std::string(a) == k;
        if (!seen) all.push_back(k);
      }
    }
    return all;
  }();
  return keys;
}

std::unique_ptr<ForceLaw> ReadForceModel(ConfigReader* r, double v_reg, std::string* model_name) {
  std::string names;
  for (const Model& m : Models()) names += (names.empty() ? "" : ", ") + std::string(m.name);
  const std::string text = r->Text("model");
  const std::string name = text.empty() ? "yield" : text;
  const Model* model = nullptr;
  for (const Model& m : Models()) {
    if (name == m.name) model = &m;
  }
  if (!model) {
    r->Fail("model", text, names, "not a force model");
    return nullptr;
  }
  *model_name = name;
  // A key that belongs to another model is an error, not silently ignored.
  for (const char* key : ModelKeys()) {
    bool own = false;
    for (const char* k : model->keys) own = own || std::string(k) == key;
    if (!own && r->Has(key)) {
      r->Fail(key, r->Text(key), "keys of model '" + name + "': " + Join(model->keys),
              "not used by model '" + name + "'");
      return nullptr;
    }
  }
  const MediumPreset* preset = nullptr;
  double phi = 0;
  if (!ReadMedium(r, &preset, &phi)) return nullptr;

  if (name == "yield") {
    YieldCoefficients c = YieldCoefficientsAt(*preset, phi);
    if (!r->Number("alpha_p", c.alpha_p, 0, kInf, true, kStress, &c.alpha_p) ||
        !r->Number("alpha_d", c.alpha_d, 0, kInf, true, kStress, &c.alpha_d) ||
        !r->Number("alpha_up", c.alpha_up, 0, kInf, true, kStress, &c.alpha_up) ||
        !r->Number("friction", c.friction, 0, kInf, false, "a friction coefficient >= 0",
                   &c.friction)) {
      return nullptr;
    }
    return std::make_unique<YieldLaw>(c, v_reg);
  }

  DynamicTerm dynamic;
  if (!ReadDynamic(r, *preset, &dynamic)) return nullptr;
  if (name == "rft") {
    RftCoefficients c = RftCoefficientsAt(*preset, phi);
    if (r->Has("zeta")) {
      double zeta;
      if (!r->Number("zeta", 0, 0, kInf, true, kStress, &zeta)) return nullptr;
      c = GenericRft(zeta);  // Li 2013's generic set scaled by zeta
    }
    return std::make_unique<RftLaw>(c, v_reg, dynamic);
  }

  // rft3d. The medium scale xi_n: by default the one that gives the medium's penetration
  // resistance, 0.875 xi_n = alpha_p, so that all models agree on a horizontal plate; with
  // critical_density and internal_friction, Agarwal 2023's xi_n = rho_c g (894 mu^3 - 386 mu^2 +
  // 89 mu).
  double mu_s = YieldCoefficientsAt(*preset, phi).friction;
  double xi_n = YieldCoefficientsAt(*preset, phi).alpha_p / kRft3dPlateFactor;
  if (!r->Number("friction", mu_s, 0, kInf, false, "a friction coefficient >= 0", &mu_s)) {
    return nullptr;
  }
  const bool has_rho = r->Has("critical_density"), has_mu = r->Has("internal_friction");
  if (has_rho != has_mu) {
    const char* given = has_rho ? "critical_density" : "internal_friction";
    r->Fail(given, r->Text(given), "critical_density and internal_friction together",
            "given alone");
    return nullptr;
  }
  if (has_rho) {
    double rho_c, mu;
    if (!r->Number("critical_density", 0, 0, kInf, true, "a density > 0 in kg/m^3", &rho_c) ||
        !r->Number("internal_friction", 0, 0, 2, true, "a friction coefficient in (0, 2]", &mu)) {
      return nullptr;
    }
    xi_n = Rft3dScale(rho_c, mu);
  }
  return std::make_unique<Rft3dLaw>(xi_n, mu_s, v_reg, dynamic);
}

}  // namespace terradyn
