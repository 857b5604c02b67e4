// The Buehler clock of RHex-class robots (Saranli, Buehler & Koditschek, IJRR 20:616 (2001)), as
// SandBot uses it (Li et al., PNAS 106:3029 (2009); physics reference, section 8): each tripod's
// hip angle turns once per period T = 2 pi / omega, slowly through the stance sweep theta_s
// (centred on the offset theta_0, the angle of a leg hanging straight down being 0) during the
// duty fraction of the period, and quickly through the remaining 2 pi - theta_s for the rest:
//
//   phase p = frac(t / T + phase_shift)
//   stance, p <  duty: theta = theta_0 - theta_s / 2 + theta_s p / duty
//   fast,   p >= duty: theta = theta_0 + theta_s / 2 + (2 pi - theta_s) (p - duty) / (1 - duty)
//
// plus 2 pi per completed turn, so the angle is continuous and increases without bound (the legs
// turn continuously). The rate is piecewise constant: it jumps where the phases meet.

#ifndef TERRADYN_APPS_SANDBOT_SANDBOT_CLOCK_H_
#define TERRADYN_APPS_SANDBOT_SANDBOT_CLOCK_H_

#include <string>

namespace terradyn::sandbot {

struct ClockParams {
  double stance_sweep = 1.0;  // theta_s, rad, in (0, 2 pi)
  double duty = 0.5;          // fraction of the period in the stance (slow) phase, in (0, 1)
  double offset = 0.0;        // theta_0, rad: centre of the stance sweep (0: leg straight down)
  double omega = 16.0;        // rad/s: 2 pi / period
};

// An empty string if the parameters are valid, else what is wrong and what is accepted.
std::string ValidateClock(const ClockParams& p);

class BuehlerClock {
 public:
  // `phase_shift` in periods: 0 for tripod A, 0.5 for tripod B. The parameters must be valid.
  BuehlerClock(const ClockParams& params, double phase_shift);

  double Angle(double t) const;  // rad
  double Rate(double t) const;   // rad/s (the right-hand rate at the phase boundaries)
  double period() const { return period_; }
  double stance_rate() const { return stance_rate_; }
  double fast_rate() const { return fast_rate_; }
  // True while the leg is in its slow (stance) phase.
  bool InStance(double t) const;

 private:
  // Completed turns and phase in [0, 1) at time t.
  void Phase(double t, double* turns, double* phase) const;

  ClockParams p_;
  double shift_;
  double period_;
  double stance_rate_;  // theta_s / (duty T)
  double fast_rate_;    // (2 pi - theta_s) / ((1 - duty) T)
};

}  // namespace terradyn::sandbot

#endif  // TERRADYN_APPS_SANDBOT_SANDBOT_CLOCK_H_
