// Parallel sweeps of SandBot walks: one shared, read-only mjModel per phi, one mjData per run,
// runs handed to std::threads in index order. Each run depends only on its model and settings,
// so results are bit-identical whatever the thread count. CSV rows keyed by (phi, omega), for
// resuming an interrupted sweep.

#ifndef TERRADYN_APPS_SANDBOT_SANDBOT_SWEEP_H_
#define TERRADYN_APPS_SANDBOT_SANDBOT_SWEEP_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "apps/common/sweep.h"
#include "apps/sandbot/sandbot_walk.h"

namespace terradyn::sandbot {

struct WalkJob {
  const mjModel* model;  // shared between jobs and threads; never written
  WalkSettings settings;
};

// Runs every job on `threads` threads (>= 1; 1 runs them in this thread) and returns the results
// in job order. `done(index, result)` is called once per finished job, under a lock, in
// completion order (for progress and streaming output); it may be empty.
std::vector<WalkResult> RunWalks(
    const std::vector<WalkJob>& jobs, int threads,
    const std::function<void(size_t index, const WalkResult& result)>& done = {});

// The progress bar of every sweep (apps/common/sweep.h).
using ProgressBar = app::ProgressBar;

// Speed-vs-omega table.
extern const char kSweepHeader[];
// One CSV row (no newline), numbers written with 12 significant digits.
std::string SweepRow(double phi, double omega, const WalkResult& r);

// Key of a (phi, omega) pair, robust to the decimal printing of the numbers.
using SweepKey = std::pair<long long, long long>;
SweepKey KeyOf(double phi, double omega);

// Reads an existing sweep CSV: its rows by key. False with a message if the file exists but its
// header is not kSweepHeader; true with no rows if it does not exist.
bool ReadSweepCsv(const std::string& path, std::vector<std::pair<SweepKey, std::string>>* rows,
                  std::string* error);

// Writes header and rows sorted by key (phi, then omega).
bool WriteSweepCsv(const std::string& path, std::vector<std::pair<SweepKey, std::string>> rows,
                   std::string* error);

}  // namespace terradyn::sandbot

#endif  // TERRADYN_APPS_SANDBOT_SANDBOT_SWEEP_H_
