// Writes the golden tables (tests/golden/README.md): for every model and medium preset, the
// reference evaluator's traction (reference_laws.h) on a fixed, seeded set of elements.
//   terradyn_golden DIR   writes DIR/<model>_<preset>.csv
// The rows depend only on the seed and the reference evaluator, so the output is the same on
// every run and machine with the same libm (the values are printed to 17 significant digits).

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "tests/reference/reference_media.h"

namespace reference {
namespace {

constexpr int kRows = 40;

struct Row {
  Vector3d n, u;
  double depth, speed, lambda;
};

// Special elements first (each of the papers' anchor cases), then seeded random leading ones.
std::vector<Row> Rows(Model model) {
  const double lambda_on = model == Model::kYield ? 0 : 1.1;
  std::vector<Row> rows = {
      {-Vector3d::UnitZ(), -Vector3d::UnitZ(), 0.05, 0.1, 0},  // plate pushed down
      {Vector3d::UnitZ(), Vector3d::UnitZ(), 0.05, 0.1, 0},    // plate pulled up
      {Vector3d::UnitX(), Vector3d::UnitX(), 0.03, 0.1, 0},    // vertical plate dragged
      {Vector3d(1, 0, -1).normalized(), Vector3d::UnitX(), 0.04, 0.1, 0},
      {Vector3d(0, 1, -1).normalized(), Vector3d(1, 1, -1).normalized(), 0.04, 0.1, lambda_on},
      {Vector3d(-0.3, 0.4, -1).normalized(), -Vector3d::UnitZ(), 0.06, 2.0, lambda_on},
      {Vector3d(0.2, -0.9, 0.1).normalized(), Vector3d(0, -1, 0), 0.02, 0.0005, 0},
      {Vector3d(0.6, 0.8, 0), Vector3d(0.6, -0.8, 0), 0.07, 0.3, 0},  // vertical face, sideways
  };
  std::mt19937 rng(20261217 + static_cast<int>(model));
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform(0, 1);
  const double speeds[] = {0.0005, 0.002, 0.1, 1, 3};
  while (static_cast<int>(rows.size()) < kRows) {
    Row r;
    r.n = Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    r.u = Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
    r.depth = 0.005 + 0.145 * uniform(rng);
    r.speed = speeds[rng() % 5];
    r.lambda = rows.size() % 2 ? lambda_on : 0;
    if (r.n.dot(r.u) > 0.01) rows.push_back(r);
  }
  return rows;
}

}  // namespace
}  // namespace reference

int main(int argc, char** argv) {
  using namespace reference;  // NOLINT: a small tool
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR  (writes DIR/<model>_<preset>.csv)\n", argv[0]);
    return 2;
  }
  for (const Model model : kModels) {
    const std::vector<Row> rows = Rows(model);
    for (const Medium& m : Media()) {
      const std::string path =
          std::string(argv[1]) + "/" + ModelName(model) + "_" + m.name + ".csv";
      FILE* f = std::fopen(path.c_str(), "w");
      if (!f) {
        std::fprintf(stderr, "cannot write %s\n", path.c_str());
        return 1;
      }
      std::fprintf(f, "# terradyn golden table: model %s, medium %s", ModelName(model),
                   m.name.c_str());
      if (m.phi > 0) std::fprintf(f, " at phi %.17g", m.phi);
      std::fprintf(f, ", regularization speed %.17g m/s, bulk density %.17g kg/m^3\n",
                   kRegularizationSpeed, m.density);
      std::fprintf(
          f, "# written by terradyn_golden from tests/reference (see tests/golden/README.md)\n");
      std::fprintf(f, "nx,ny,nz,ux,uy,uz,depth,speed,lambda,tx,ty,tz\n");
      for (const Row& r : rows) {
        const Vector3d t = ReferenceTraction(model, m, r.n, r.u, r.depth, r.speed, r.lambda);
        std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                     r.n.x(), r.n.y(), r.n.z(), r.u.x(), r.u.y(), r.u.z(), r.depth, r.speed,
                     r.lambda, t.x(), t.y(), t.z());
      }
      std::fclose(f);
    }
  }
  return 0;
}
