// Strict reading of one plugin instance's config keys. Every failure produces one message that
// names the instance, the key, the value and what is accepted.

#ifndef TERRADYN_PLUGIN_GRANULAR_CONFIG_H_
#define TERRADYN_PLUGIN_GRANULAR_CONFIG_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace terradyn {

// Parses a whole string (surrounding blanks allowed) as a finite number.
bool ParseNumber(const std::string& text, double* out);

// A number as a message shows it (%g-like: 1e+10, 0.001).
std::string FormatNumber(double v);

// Splits on blanks.
std::vector<std::string> SplitNames(const std::string& text);

// Positions the keys accept (surface, memory_extent; m) and the largest tagged geom's bounding
// radius lie within +-kMaxCoordinate: far beyond any scene (1000 km), and with the other keys'
// bounds it keeps every depth, area, stress and force finite (README, "Config keys").
inline constexpr double kMaxCoordinate = 1e6;

// The accepted values of a number: lo <= v <= hi, with strict ends where open.
struct Range {
  double lo, hi;
  bool open_lo = false, open_hi = false;
  bool Contains(double v) const {
    return (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
  }
};

class ConfigReader {
 public:
  ConfigReader(const mjModel* m, int instance, const char* plugin_name);

  const std::string& instance_name() const { return instance_name_; }

  // The value as written ("" when the key is not set), blanks trimmed.
  std::string Text(const char* key) const;
  bool Has(const char* key) const { return !Text(key).empty(); }

  // A number from `key`, or `fallback` when unset. Fails unless `range` contains it. `accepted`
  // describes the range for the message.
  bool Number(const char* key, double fallback, const Range& range, const std::string& accepted,
              double* out);

  // Records a failure about `key`; returns false for convenient `return Fail(...)`.
  bool Fail(const char* key, const std::string& value, const std::string& accepted,
            const std::string& problem = "");
  // Records a failure not tied to one value (the instance is prefixed).
  bool FailMessage(const std::string& message);

  const std::string& error() const { return error_; }

 private:
  const mjModel* m_;
  int instance_;
  std::string plugin_name_;
  std::string instance_name_;
  std::string error_;
};

}  // namespace terradyn

#endif  // TERRADYN_PLUGIN_GRANULAR_CONFIG_H_
