// Parallel, deterministic, resumable sweeps shared by the apps: jobs handed to std::threads in
// index order (each job must depend only on its own inputs, so that results are the same whatever
// the thread count), a progress bar, and CSV tables keyed by their leading columns, for resuming
// an interrupted sweep.

#ifndef TERRADYN_APPS_COMMON_SWEEP_H_
#define TERRADYN_APPS_COMMON_SWEEP_H_

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace terradyn::app {

// Runs run(i) for i in [0, count) on `threads` threads (>= 1; 1 runs them in this thread) and
// returns the results in index order. `done(i, result)` is called once per finished job, under a
// lock, in completion order (for progress and streaming output); it may be empty.
template <class Result>
std::vector<Result> RunParallel(size_t count, int threads, const std::function<Result(size_t)>& run,
                                const std::function<void(size_t, const Result&)>& done = {}) {
  std::vector<Result> results(count);
  std::atomic<size_t> next{0};
  std::mutex lock;
  const auto work = [&]() {
    for (size_t i = next++; i < count; i = next++) {
      Result r = run(i);
      std::lock_guard<std::mutex> guard(lock);
      results[i] = std::move(r);
      if (done) done(i, results[i]);
    }
  };
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(count)));
  if (n == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  return results;
}

// Worker threads by default: the machine's cores (at least 1).
int DefaultThreads();

// A progress bar on stderr: "[#####.....] done/total runs, elapsed s". Redrawn in place on a
// terminal; on anything else one line per tenth of the work.
class ProgressBar {
 public:
  ProgressBar(std::string label, size_t total);
  void Update(size_t done);
  void Finish();

 private:
  std::string label_;
  size_t total_;
  bool tty_;
  int last_tenth_ = -1;
  double start_;
};

// A CSV table whose rows are keyed by their first `key_columns` numbers (rounded to 1e-6, so that
// the key does not depend on how the numbers were printed). Rows are kept sorted by key.
class KeyedCsv {
 public:
  using Key = std::vector<long long>;
  KeyedCsv(std::string header, int key_columns);

  static Key KeyOf(const std::vector<double>& leading);
  // Reads an existing table. False with a message if the file exists but its header differs;
  // true with no rows if it does not exist. Rows cut short by an interrupted write are skipped.
  bool Read(const std::string& path, std::string* error);
  bool Has(const Key& key) const;
  // Adds or replaces the row (no newline).
  void Put(const Key& key, const std::string& row);
  bool Write(const std::string& path, std::string* error) const;
  const std::vector<std::pair<Key, std::string>>& rows() const { return rows_; }
  const std::string& header() const { return header_; }

 private:
  std::string header_;
  int key_columns_;
  std::vector<std::pair<Key, std::string>> rows_;  // sorted by key
};

// "%.12g" of each value joined by commas (no newline).
std::string CsvNumbers(const std::vector<double>& values);

}  // namespace terradyn::app

#endif  // TERRADYN_APPS_COMMON_SWEEP_H_
