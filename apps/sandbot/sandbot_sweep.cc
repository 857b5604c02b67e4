#include "apps/sandbot/sandbot_sweep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

namespace terradyn::sandbot {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return buf;
}

}  // namespace

std::vector<WalkResult> RunWalks(
    const std::vector<WalkJob>& jobs, int threads,
    const std::function<void(size_t index, const WalkResult& result)>& done) {
  std::vector<WalkResult> results(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex lock;
  const auto work = [&]() {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      WalkResult r = Walk(jobs[i].model, jobs[i].settings);
      std::lock_guard<std::mutex> guard(lock);
      results[i] = std::move(r);
      if (done) done(i, results[i]);
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(jobs.size())));
  if (n == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  return results;
}

ProgressBar::ProgressBar(std::string label, size_t total)
    : label_(std::move(label)), total_(total), tty_(isatty(STDERR_FILENO) != 0), start_(Now()) {
  Update(0);
}

void ProgressBar::Update(size_t done) {
  constexpr int kWidth = 30;
  const double share = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const int tenth = static_cast<int>(std::floor(share * 10));
  if (!tty_ && tenth == last_tenth_) return;
  last_tenth_ = tenth;
  const int filled = static_cast<int>(std::lround(share * kWidth));
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  std::fprintf(stderr, "%s%s [%s] %zu/%zu runs, %.1f s%s", tty_ ? "\r" : "", label_.c_str(),
               bar.c_str(), done, total_, Now() - start_, tty_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressBar::Finish() {
  if (tty_) std::fprintf(stderr, "\n");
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
