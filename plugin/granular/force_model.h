// The `model` key and the keys of each force model: reads the medium and builds the force law.

#ifndef TERRADYN_PLUGIN_GRANULAR_FORCE_MODEL_H_
#define TERRADYN_PLUGIN_GRANULAR_FORCE_MODEL_H_

#include <memory>
#include <string>
#include <vector>

#include "plugin/core/force_law.h"
#include "plugin/granular/config.h"

namespace terradyn {

// Keys every model uses, and each model's own keys; a key of another model is refused.
const std::vector<const char*>& CommonKeys();
const std::vector<const char*>& ModelKeys();  // the union over all models

// Reads model, medium, phi and the chosen model's keys; on failure records the error in *r and
// returns nullptr. *model_name receives the model chosen.
std::unique_ptr<ForceLaw> ReadForceModel(ConfigReader* r, double regularization_speed,
                                         std::string* model_name);

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_GRANULAR_FORCE_MODEL_H_
