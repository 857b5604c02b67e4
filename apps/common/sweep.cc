#include "apps/common/sweep.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace terradyn::app {
namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int DefaultThreads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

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

KeyedCsv::KeyedCsv(std::string header, int key_columns)
    : header_(std::move(header)), key_columns_(key_columns) {}

KeyedCsv::Key KeyedCsv::KeyOf(const std::vector<double>& leading) {
  Key key;
  for (double v : leading) key.push_back(std::llround(v * 1e6));
  return key;
}

bool KeyedCsv::Read(const std::string& path, std::string* error) {
  rows_.clear();
  std::ifstream in(path);
  if (!in) return true;
  std::string line;
  if (!std::getline(in, line)) return true;
  if (line != header_) {
    *error = "'" + path + "' is not a table of this version (its header differs)";
    return false;
  }
  const auto columns = std::count(header_.begin(), header_.end(), ',');
  while (std::getline(in, line)) {
    if (line.empty() || std::count(line.begin(), line.end(), ',') != columns) continue;
    std::stringstream s(line);
    std::vector<double> leading;
    std::string item;
    bool ok = true;
    for (int k = 0; k < key_columns_ && ok; ++k) {
      char* end = nullptr;
      ok = static_cast<bool>(std::getline(s, item, ','));
      const double v = ok ? std::strtod(item.c_str(), &end) : 0;
      ok = ok && !item.empty() && *end == '\0';
      leading.push_back(v);
    }
    if (ok) Put(KeyOf(leading), line);
  }
  return true;
}

bool KeyedCsv::Has(const Key& key) const {
  return std::binary_search(rows_.begin(), rows_.end(), std::make_pair(key, std::string()),
                            [](const auto& a, const auto& b) { return a.first < b.first; });
}

void KeyedCsv::Put(const Key& key, const std::string& row) {
  auto it = std::lower_bound(rows_.begin(), rows_.end(), key,
                             [](const auto& a, const Key& k) { return a.first < k; });
  if (it != rows_.end() && it->first == key) {
    it->second = row;
  } else {
    rows_.insert(it, {key, row});
  }
}

bool KeyedCsv::Write(const std::string& path, std::string* error) const {
  std::ofstream out(path);
  if (!out) {
    *error = "cannot write '" + path + "'";
    return false;
  }
  out << header_ << '\n';
  for (const auto& [key, row] : rows_) out << row << '\n';
  if (!out) *error = "cannot write '" + path + "'";
  return static_cast<bool>(out);
}

std::string CsvNumbers(const std::vector<double>& values) {
  std::string row;
  char buf[32];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%.12g", values[i]);
    row += (i ? "," : "") + std::string(buf);
  }
  return row;
}

}  // namespace terradyn::app
