#include "tests/render/image_probe.h"

#include <cmath>

namespace terradyn::testing {

bool Project(const mjvScene& scn, int width, int height, const double p[3], int* x, int* y) {
  // Mono rendering uses the mean of the two eyes (camera[0] is the left eye, ipd / 2 aside).
  const mjvGLCamera c = mjv_averageCamera(scn.camera, scn.camera + 1);
  double forward[3], up[3], right[3], v[3];
  for (int k = 0; k < 3; ++k) {
    forward[k] = c.forward[k];
    up[k] = c.up[k];
    v[k] = p[k] - c.pos[k];
  }
  mju_cross(right, forward, up);
  const double depth = mju_dot3(v, forward);
  if (!(depth > 0)) return false;
  const double ny = mju_dot3(v, up) / depth * c.frustum_near;
  const double nx = mju_dot3(v, right) / depth * c.frustum_near;
  const double half_width = 0.5 * (c.frustum_top - c.frustum_bottom) * width / height;
  const double fx = (nx - (c.frustum_center - half_width)) / (2 * half_width);
  const double fy = (ny - c.frustum_bottom) / (c.frustum_top - c.frustum_bottom);
  *x = static_cast<int>(std::lround(fx * width));
  *y = static_cast<int>(std::lround((1 - fy) * height));
  return *x >= 0 && *x < width && *y >= 0 && *y < height;
}

void MeanColor(const render::Image& image, int x, int y, double rgb[3]) {
  rgb[0] = rgb[1] = rgb[2] = 0;
  int n = 0;
  for (int j = y - 2; j <= y + 2; ++j) {
    for (int i = x - 2; i <= x + 2; ++i) {
      if (i < 0 || j < 0 || i >= image.width || j >= image.height) continue;
      for (int k = 0; k < 3; ++k) rgb[k] += image.At(i, j)[k];
      ++n;
    }
  }
  for (int k = 0; k < 3; ++k) rgb[k] /= n;
}

}  // namespace terradyn::testing
