#include "plugin/core/shear_band.h"

#include <algorithm>
#include <cmath>

namespace terradyn {

ShearBand::ShearBand(const ShearBandParams& params)
    : p_(params),
      amplitude_(
          params.phi > params.phi_c
              ? std::min(params.max_amplitude, params.amplitude_gain * (params.phi - params.phi_c))
              : 0) {}

void ShearBand::Advance(double* state, double travel, double depth) const {
  if (amplitude_ == 0 || !(depth > 0) || !(travel > 0)) return;
  double u = state[0] + travel / (p_.period_per_depth * depth);
  // A period so short that the phase overflows (depth and period near zero): the band fails
  // constantly and its phase means nothing; keep it rather than write inf - inf = NaN.
  if (!std::isfinite(u)) return;
  u -= std::floor(u);
  state[0] = u;
}

}  // namespace terradyn
