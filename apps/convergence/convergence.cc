// terradyn_convergence: net granular force against element size, per shape and force model,
// through the plugin (the curve behind the element_size default). Writes convergence.csv with the
// relative difference from the finest size; scripts/plot_convergence.py draws it.

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/common/app.h"
#include "apps/common/probe.h"

namespace terradyn {
namespace {

struct Case {
  const char* name;
  app::Probe probe;
};

std::vector<Case> Cases(const std::string& medium) {
  std::vector<Case> cases;
  app::Probe sphere;
  sphere.shape = "sphere";
  sphere.size = "0.02";
  sphere.pos = {0, 0, -0.01};
  sphere.vel = {0, 0, -0.05};
  cases.push_back({"sphere r 2 cm, centre 1 cm deep, pushed down", sphere});
  app::Probe cylinder;
  cylinder.shape = "cylinder";
  cylinder.size = "0.015 0.05";
  cylinder.pos = {0, 0, -0.05};
  cylinder.euler = {90, 0, 7};  // axis horizontal, turned 7 deg off the grid
  cylinder.vel = {0.1, 0, 0};
  cases.push_back({"cylinder r 1.5 cm, axis 5 cm deep, dragged sideways", cylinder});
  app::Probe capsule;
  capsule.shape = "capsule";
  capsule.size = "0.01 0.02";
  capsule.pos = {0, 0, -0.01};
  capsule.euler = {90, 0, 0};
  capsule.vel = {0.05, 0.02, -0.03};
  capsule.angvel = {0, 1, 0};
  cases.push_back({"capsule r 1 cm, half buried, oblique and turning", capsule});
  for (Case& c : cases) c.probe.config = {{"medium", medium}};
  return cases;
}

int Main(int argc, char** argv) {
  app::Options opt("terradyn_convergence",
                   {{"medium", {"glass_beads_3mm", "medium preset"}},
                    {"models", {"yield,rft,rft3d", "force models"}},
                    {"sizes",
                     {"0.016,0.01,0.008,0.005,0.004,0.0025,0.002,0.00125,0.001",
                      "element sizes, m (the finest, 0.5 mm, is the reference)"}},
                    {"out", {"results/convergence", "output folder"}}},
                   argc, argv);
  std::vector<std::string> models;
  {
    std::stringstream in(opt.Text("models"));
    std::string item;
    while (std::getline(in, item, ',')) models.push_back(item);
  }
  std::vector<double> sizes = opt.Numbers("sizes");
  for (double h : sizes) {
    if (!(h > 0)) app::Die("option --sizes: every size must be > 0");
  }
  constexpr double kReference = 0.0005;
  const std::string out = opt.Text("out");
  app::MakeFolder(out);
  std::ofstream csv(out + "/convergence.csv");
  csv.precision(10);
  csv << "case,model,element_size_m,elements,force_N,relative_difference\n";
  std::printf("terradyn_convergence: |F| against element size (reference: 0.5 mm)\n");
  for (const Case& c : Cases(opt.Text("medium"))) {
    for (const std::string& model : models) {
      app::Probe p = c.probe;
      p.config.push_back({"model", model});
      const auto at = [&](double h) {
        app::Probe q = p;
        std::ostringstream s;
        s.precision(10);
        s << h;
        q.config.push_back({"element_size", s.str()});
        return app::EvaluateProbe(q);
      };
      const Eigen::Vector3d reference = at(kReference).force;
      std::printf("  %s, %s: |F| = %.5g N at 0.5 mm\n   ", c.name, model.c_str(), reference.norm());
      for (double h : sizes) {
        const app::ProbeResult r = at(h);
        const double diff = (r.force - reference).norm() / reference.norm();
        csv << '"' << c.name << "\"," << model << ',' << h << ',' << r.elements << ','
            << r.force.norm() << ',' << diff << '\n';
        std::printf(" %.3gmm:%.2e", h * 1e3, diff);
      }
      std::printf("\n");
      std::fflush(stdout);
    }
  }
  std::printf("Wrote %s/convergence.csv\n", out.c_str());
  return 0;
}

}  // namespace
}  // namespace terradyn

int main(int argc, char** argv) { return terradyn::Main(argc, argv); }
