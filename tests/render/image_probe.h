// Reading rendered images in tests: where a world point lands in the frame, and local colours.

#ifndef TERRADYN_TESTS_RENDER_IMAGE_PROBE_H_
#define TERRADYN_TESTS_RENDER_IMAGE_PROBE_H_

#include <mujoco/mujoco.h>

#include "apps/render/renderer.h"

namespace terradyn::testing {

// Pixel (column, row from the top) of a world point seen by the scene's camera (perspective);
// false when it lies behind the camera or outside the frame.
bool Project(const mjvScene& scn, int width, int height, const double p[3], int* x, int* y);

// Mean colour of the 5 x 5 pixels around (x, y).
void MeanColor(const render::Image& image, int x, int y, double rgb[3]);

}  // namespace terradyn::testing

#endif  // TERRADYN_TESTS_RENDER_IMAGE_PROBE_H_
