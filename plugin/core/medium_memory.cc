#include "plugin/core/medium_memory.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

MediumMemory::MediumMemory(const MemoryParams& params)
    : p_(params),
      nx_(static_cast<int>(CellsAlong(params.x_min, params.x_max, params.cell))),
      ny_(static_cast<int>(CellsAlong(params.y_min, params.y_max, params.cell))) {}

long long MediumMemory::CellsAlong(double lo, double hi, double cell) {
  const double n = std::ceil((hi - lo) / cell - 1e-9);
  // Saturated (NaN included) before the cast, which is undefined beyond long long, and so that
  // the product of two counts cannot overflow; callers refuse grids this large.
  if (!(n < static_cast<double>(kMaxCellsAlong))) return kMaxCellsAlong;
  return std::max(1LL, static_cast<long long>(n));
}

void MediumMemory::Reset(double* state) const {
  for (long long c = 0; c < cells(); ++c) {
    double* s = state + kStatePerCell * c;
    s[0] = 0;   // D
    s[1] = 0;   // T
    s[2] = 0;   // z
    s[3] = -1;  // b: nobody
    s[4] = 0;   // D0
    s[5] = 0;   // z0
  }
}

long long MediumMemory::CellAt(double x, double y) const {
  const double fx = (x - p_.x_min) / p_.cell, fy = (y - p_.y_min) / p_.cell;
  if (!(fx >= 0 && fy >= 0 && fx < nx_ && fy < ny_)) return -1;
  return static_cast<long long>(fy) * nx_ + static_cast<long long>(fx);
}

double MediumMemory::Decay(double elapsed) const {
  if (std::isinf(p_.relax_time) || !(elapsed > 0)) return 1;
  const double x = elapsed / p_.relax_time;
  // Most deposits follow one a step earlier (x ~ dt / relax_time): the series to x^3 is exact to
  // x^4 / 24 < 5e-10 there, and much cheaper than exp.
  if (x < 0.01) return 1 - x * (1 - x * (0.5 - x / 6));
  return std::exp(-x);
}

double MediumMemory::Relaxed(double value, double elapsed) const {
  if (!(value > 0)) return value;
  return value * Decay(elapsed);
}

double MediumMemory::Disturbance(const double* state, long long cell, double time) const {
  const double* s = state + kStatePerCell * cell;
  return Relaxed(s[0], time - s[1]);
}

double MediumMemory::Scale(const double* state, double x, double y, double depth, double time,
                           int id) const {
  const long long c = CellAt(x, y);
  if (c < 0) return 1;
  const double* s = state + kStatePerCell * c;
  const bool own_visit = static_cast<int>(s[3]) == id && time - s[1] < p_.hold;
  const double d = own_visit ? s[4] : s[0];
  if (!(d > 0)) return 1;
  const double z = own_visit ? s[5] : s[2];
  const double fade = 0.5 * p_.cell;
  const double below = std::clamp((z - depth) / fade + 0.5, 0.0, 1.0);
  const double w = Relaxed(d, time - s[1]) * below;
  return 1 - w * (1 - p_.loosened_ratio);
}

void MediumMemory::AddTo(double* state, long long c, double depth, double amount, double time,
                         int id) const {
  double* s = state + kStatePerCell * c;
  const double elapsed = time - s[1];
  const bool same_visit = static_cast<int>(s[3]) == id && elapsed < p_.hold;
  const double decay = s[0] > 0 ? Decay(elapsed) : 1;
  s[0] *= decay;
  if (same_visit) {
    s[4] *= decay;
  } else {  // a new visit: remember the cell as this intruder found it
    s[3] = id;
    s[4] = s[0];
    s[5] = s[2];
  }
  s[0] = std::min(1.0, s[0] + amount);
  s[1] = time;
  s[2] = std::max(s[2], depth);
}

void MediumMemory::Deposit(double* state, double x, double y, double depth, double area,
                           double normal_speed, double dt, double time, int id) const {
  const long long c = CellAt(x, y);
  if (c < 0 || !(depth > 0) || !(normal_speed > 0)) return;
  const double column = p_.cell * p_.cell * std::max(depth, p_.cell);
  AddTo(state, c, depth, p_.gain * area * normal_speed * dt / column, time, id);
}

void MediumMemory::DepositDisk(double* state, double x, double y, double radius, double depth,
                               double volume, double time, int id) const {
  if (!(depth > 0) || !(volume > 0)) return;
  // Cell index range of the disk's bounding box, clipped to the grid.
  const auto index = [this](double v, double lo, int n) {
    return std::clamp(static_cast<long long>(std::floor((v - lo) / p_.cell)), 0LL,
                      static_cast<long long>(n) - 1);
  };
  const long long i0 = index(x - radius, p_.x_min, nx_), i1 = index(x + radius, p_.x_min, nx_);
  const long long j0 = index(y - radius, p_.y_min, ny_), j1 = index(y + radius, p_.y_min, ny_);
  const double r2 = radius * radius;
  // Row j's cells with centres inside the disk form one run [*lo, *hi] (empty if *lo > *hi).
  const auto row = [&](long long j, long long* lo, long long* hi) {
    const double cy = p_.y_min + (static_cast<double>(j) + 0.5) * p_.cell - y;
    *lo = 1;
    *hi = 0;
    if (cy * cy > r2) return;
    const double half = std::sqrt(r2 - cy * cy);
    *lo = std::max(i0, static_cast<long long>(std::ceil((x - half - p_.x_min) / p_.cell - 0.5)));
    *hi = std::min(i1, static_cast<long long>(std::floor((x + half - p_.x_min) / p_.cell - 0.5)));
  };
  long long n = 0;
  for (long long j = j0; j <= j1; ++j) {
    long long lo, hi;
    row(j, &lo, &hi);
    n += std::max(0LL, hi - lo + 1);
  }
  if (n == 0) {
    if (CellAt(x, y) >= 0) Deposit(state, x, y, depth, volume, 1, 1, time, id);
    return;
  }
  const double amount =
      p_.gain * volume / (static_cast<double>(n) * p_.cell * p_.cell * std::max(depth, p_.cell));
  for (long long j = j0; j <= j1; ++j) {
    long long lo, hi;
    row(j, &lo, &hi);
    for (long long i = lo; i <= hi; ++i) AddTo(state, j * nx_ + i, depth, amount, time, id);
  }
}

}  // namespace terradyn
