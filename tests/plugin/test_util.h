// Helpers for the MuJoCo-level tests: load libterradyn once, compile MJCF from strings.

#ifndef TERRADYN_TESTS_PLUGIN_TEST_UTIL_H_
#define TERRADYN_TESTS_PLUGIN_TEST_UTIL_H_

#include <mujoco/mujoco.h>

#include <string>

namespace terradyn::testing {

// Loads the plugin library named by $TERRADYN_PLUGIN (once per process).
void LoadPlugin();

// Compiles MJCF text; nullptr with MuJoCo's message in *error on failure.
mjModel* LoadXml(const std::string& xml, std::string* error);

// A bed at z = 0 (visual plane "bed"), a plugin instance "bed" with the given <config> lines, and
// `bodies` inside the worldbody.
std::string Scene(const std::string& config, const std::string& bodies,
                  const std::string& option = "<option timestep=\"0.001\"/>");

}  // namespace terradyn::testing

#endif  // TERRADYN_TESTS_PLUGIN_TEST_UTIL_H_
