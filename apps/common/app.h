// Small helpers shared by the headless apps: command-line options, scene loading with config
// overrides, result folders. Errors are reported once, clearly, and end the app with exit code 2.

#ifndef TERRADYN_APPS_COMMON_APP_H_
#define TERRADYN_APPS_COMMON_APP_H_

#include <mujoco/mujoco.h>

#include <map>
#include <string>
#include <vector>

namespace terradyn::app {

// Prints "<app>: error: <message>" to stderr and exits with status 2.
[[noreturn]] void Die(const std::string& message);

// --key value options. Unknown keys are an error naming the accepted ones.
class Options {
 public:
  // `spec` maps each accepted key (without "--") to its default value and help text.
  struct Spec {
    std::string fallback;
    std::string help;
  };
  Options(std::string app, std::map<std::string, Spec> spec, int argc, char** argv);

  std::string Text(const std::string& key) const;
  double Number(const std::string& key) const;                // finite number
  double Positive(const std::string& key) const;              // > 0
  std::vector<double> Numbers(const std::string& key) const;  // comma-separated
  const std::string& app() const { return app_; }

 private:
  std::string app_;
  std::map<std::string, Spec> spec_;
  std::map<std::string, std::string> values_;
};

// Sets <config key="key" value="value"/> in every plugin instance of the MJCF text (replacing the
// value when the key is present, adding the element otherwise).
std::string SetPluginConfig(const std::string& xml, const std::string& key,
                            const std::string& value);

// Compiles MJCF text; on failure Die()s with MuJoCo's message.
mjModel* LoadModelFromText(const std::string& xml, const std::string& label);

// Reads a whole file, or Die()s.
std::string ReadFile(const std::string& path);

// Creates a folder (and parents), or Die()s.
void MakeFolder(const std::string& path);

// Index of the plugin instance of the given plugin name, or Die()s.
int FindPluginInstance(const mjModel* m, const char* plugin_name);

}  // namespace terradyn::app

#endif  // TERRADYN_APPS_COMMON_APP_H_
