#include "apps/sandbot/sandbot_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace terradyn::sandbot {
namespace {

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return buf;
}

}  // namespace

std::vector<WalkResult> RunWalks(
    const std::vector<WalkJob>& jobs, int threads,
    const std::function<void(size_t index, const WalkResult& result)>& done) {
  return app::RunParallel<WalkResult>(
      jobs.size(), threads, [&jobs](size_t i) { return Walk(jobs[i].model, jobs[i].settings); },
      done);
}

const char kSweepHeader[] =
    "phi,omega_rad_s,speed_m_s,speed_std_m_s,speed_first_half_m_s,speed_second_half_m_s,"
    "height_mean_m,height_min_m,leg_depth_max_m,lateral_m,yaw_deg,torque_max_Nm,torque_rms_Nm,"
    "tracking_error_max_rad,finite";

std::string SweepRow(double phi, double omega, const WalkResult& r) {
  const double values[] = {phi,
                           omega,
                           r.speed,
                           r.speed_std,
                           r.speed_first,
                           r.speed_second,
                           r.height_mean,
                           r.height_min,
                           r.leg_depth_max,
                           r.lateral,
                           r.yaw_deg,
                           r.torque_max,
                           r.torque_rms,
                           r.tracking_error_max};
  std::string row;
  for (double v : values) row += Number(v) + ",";
  return row + (r.finite ? "1" : "0");
}

SweepKey KeyOf(double phi, double omega) {
  return {std::llround(phi * 1e6), std::llround(omega * 1e6)};
}

bool ReadSweepCsv(const std::string& path, std::vector<std::pair<SweepKey, std::string>>* rows,
                  std::string* error) {
  rows->clear();
  std::ifstream in(path);
  if (!in) return true;
  std::string line;
  if (!std::getline(in, line)) return true;
  if (line != kSweepHeader) {
    *error = "'" + path + "' is not a sweep table of this version (its header differs)";
    return false;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::stringstream s(line);
    std::string phi, omega;
    char* end_phi = nullptr;
    char* end_omega = nullptr;
    if (!std::getline(s, phi, ',') || !std::getline(s, omega, ',')) continue;
    const double p = std::strtod(phi.c_str(), &end_phi);
    const double w = std::strtod(omega.c_str(), &end_omega);
    // A row cut short by an interrupted write has fewer columns: skip it (it is recomputed).
    if (*end_phi || *end_omega ||
        std::count(line.begin(), line.end(), ',') !=
            std::count(kSweepHeader, kSweepHeader + sizeof(kSweepHeader), ',')) {
      continue;
    }
    rows->emplace_back(KeyOf(p, w), line);
  }
  return true;
}

bool WriteSweepCsv(const std::string& path, std::vector<std::pair<SweepKey, std::string>> rows,
                   std::string* error) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::ofstream out(path);
  if (!out) {
    *error = "cannot write '" + path + "'";
    return false;
  }
  out << kSweepHeader << '\n';
  for (const auto& [key, row] : rows) out << row << '\n';
  return static_cast<bool>(out);
}

}  // namespace terradyn::sandbot
