// The C API of libterradyn (c_api.h).

#include "plugin/granular/c_api.h"

#include <cmath>
#include <limits>
#include <string>

#include "plugin/core/medium.h"
#include "plugin/granular/granular.h"

namespace {

const terradyn::MediumPreset* Preset(int medium) {
  const auto& presets = terradyn::MediumPresets();
  if (medium < 0 || static_cast<size_t>(medium) >= presets.size()) return nullptr;
  return &presets[static_cast<size_t>(medium)];
}

const terradyn::Granular* Instance(const mjModel* m, const mjData* d, int instance) {
  if (!m || !d) return nullptr;
  return terradyn::Granular::FromData(m, d, instance);
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

extern "C" {

int terradyn_api_version(void) { return 1; }

const char* terradyn_mujoco_version(void) {
  static const std::string version = std::to_string(mjVERSION_HEADER / 1000000) + "." +
                                     std::to_string(mjVERSION_HEADER / 1000 % 1000) + "." +
                                     std::to_string(mjVERSION_HEADER % 1000);
  return version.c_str();
}

int terradyn_medium_count(void) { return static_cast<int>(terradyn::MediumPresets().size()); }

const char* terradyn_medium_name(int medium) {
  const terradyn::MediumPreset* p = Preset(medium);
  return p ? p->name : nullptr;
}

const char* terradyn_medium_description(int medium) {
  const terradyn::MediumPreset* p = Preset(medium);
  return p ? p->description : nullptr;
}

int terradyn_medium_phi_range(int medium, double* phi_min, double* phi_max) {
  const terradyn::MediumPreset* p = Preset(medium);
  if (!p) return -1;
  if (phi_min) *phi_min = p->phi_dependent ? p->phi_min : kNaN;
  if (phi_max) *phi_max = p->phi_dependent ? p->phi_max : kNaN;
  return p->phi_dependent ? 1 : 0;
}

int terradyn_medium_coefficients(int medium, double phi, double out[5]) {
  const terradyn::MediumPreset* p = Preset(medium);
  if (!p || !out) return -1;
  if (p->phi_dependent && !(phi >= p->phi_min && phi <= p->phi_max)) return -1;
  const terradyn::YieldCoefficients c = terradyn::YieldCoefficientsAt(*p, phi);
  out[0] = c.alpha_p;
  out[1] = c.alpha_d;
  out[2] = c.alpha_up;
  out[3] = c.friction;
  out[4] = p->bulk_density;
  return 0;
}

int terradyn_is_instance(const mjModel* m, const mjData* d, int instance) {
  if (d) return Instance(m, d, instance) ? 1 : 0;
  if (!m || instance < 0 || instance >= m->nplugin) return 0;
  const mjpPlugin* p = mjp_getPluginAtSlot(m->plugin[instance]);
  return p && std::string(p->name) == terradyn::kGranularPluginName ? 1 : 0;
}

int terradyn_body_count(const mjModel* m, const mjData* d, int instance) {
  const terradyn::Granular* g = Instance(m, d, instance);
  return g ? static_cast<int>(g->bodies().size()) : -1;
}

int terradyn_body_id(const mjModel* m, const mjData* d, int instance, int slot) {
  const terradyn::Granular* g = Instance(m, d, instance);
  if (!g || slot < 0 || static_cast<size_t>(slot) >= g->bodies().size()) return -1;
  return g->bodies()[static_cast<size_t>(slot)];
}

int terradyn_body_wrench(const mjModel* m, const mjData* d, int instance, int slot, double force[3],
                         double torque[3]) {
  const terradyn::Granular* g = Instance(m, d, instance);
  if (!g || slot < 0 || static_cast<size_t>(slot) >= g->bodies().size()) return -1;
  const terradyn::Wrench w = g->AppliedWrench(static_cast<size_t>(slot));
  for (int k = 0; k < 3; ++k) {
    if (force) force[k] = w.force[k];
    if (torque) torque[k] = w.torque[k];
  }
  return w.active_elements;
}

long long terradyn_element_count(const mjModel* m, const mjData* d, int instance) {
  const terradyn::Granular* g = Instance(m, d, instance);
  return g ? g->element_count() : -1;
}

long long terradyn_active_elements(const mjModel* m, const mjData* d, int instance) {
  const terradyn::Granular* g = Instance(m, d, instance);
  if (!g) return -1;
  long long n = 0;
  for (const auto& tg : g->geoms()) n += tg.wrench.active_elements;
  return n;
}

double terradyn_stable_timestep(const mjModel* m, const mjData* d, int instance, int* body) {
  const terradyn::Granular* g = Instance(m, d, instance);
  if (body) *body = g ? g->stable_body() : -1;
  return g ? g->stable_timestep() : kNaN;
}

double terradyn_surface_height(const mjModel* m, const mjData* d, int instance) {
  const terradyn::Granular* g = Instance(m, d, instance);
  return g ? g->surface_height() : kNaN;
}

}  // extern "C"
