#include "apps/sandbot/sandbot_clock.h"

#include <cmath>
#include <sstream>

namespace terradyn::sandbot {
namespace {
constexpr double kTwoPi = 6.283185307179586476925;
}  // namespace

std::string ValidateClock(const ClockParams& p) {
  std::ostringstream s;
  if (!(p.stance_sweep > 0 && p.stance_sweep < kTwoPi)) {
    s << "stance sweep " << p.stance_sweep << " rad; accepted: (0, 2 pi)";
  } else if (!(p.duty > 0 && p.duty < 1)) {
    s << "duty " << p.duty << "; accepted: (0, 1)";
  } else if (!std::isfinite(p.offset)) {
    s << "offset " << p.offset << "; accepted: a finite angle in rad";
  } else if (!(p.omega > 0 && std::isfinite(p.omega))) {
    s << "omega " << p.omega << " rad/s; accepted: a finite number > 0";
  }
  return s.str();
}

BuehlerClock::BuehlerClock(const ClockParams& params, double phase_shift)
    : p_(params),
      shift_(phase_shift),
      period_(kTwoPi / params.omega),
      stance_rate_(params.stance_sweep / (params.duty * period_)),
      fast_rate_((kTwoPi - params.stance_sweep) / ((1 - params.duty) * period_)) {}

void BuehlerClock::Phase(double t, double* turns, double* phase) const {
  const double cycles = t / period_ + shift_;
  *turns = std::floor(cycles);
  *phase = cycles - *turns;
  if (*phase >= 1) {  // rounding of cycles - floor(cycles) just below an integer
    *turns += 1;
    *phase = 0;
  }
}

double BuehlerClock::Angle(double t) const {
  double turns, p;
  Phase(t, &turns, &p);
  double theta;
  if (p < p_.duty) {
    theta = p_.offset - p_.stance_sweep / 2 + p_.stance_sweep * p / p_.duty;
  } else {
    theta = p_.offset + p_.stance_sweep / 2 +
            (kTwoPi - p_.stance_sweep) * (p - p_.duty) / (1 - p_.duty);
  }
  return theta + kTwoPi * turns;
}

double BuehlerClock::Rate(double t) const { return InStance(t) ? stance_rate_ : fast_rate_; }

bool BuehlerClock::InStance(double t) const {
  double turns, p;
  Phase(t, &turns, &p);
  return p < p_.duty;
}

}  // namespace terradyn::sandbot
