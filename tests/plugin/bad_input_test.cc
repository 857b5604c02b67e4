// Every kind of bad input makes the model fail to load with one message naming the instance, the
// key, the value and what is accepted.

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "tests/plugin/test_util.h"

namespace terradyn::testing {
namespace {

constexpr char kPlate[] = R"(
    <body name="plate" pos="0 0 0.1"><plugin instance="bed"/><joint type="slide" axis="0 0 1"/>
      <geom name="plate" type="box" size="0.02 0.02 0.002" mass="0.1"/></body>
    <body name="other" pos="0.5 0 0.1"><joint type="slide" axis="0 0 1"/>
      <geom name="other" type="sphere" size="0.01" mass="0.1"/></body>)";

std::string Config(const std::string& extra, const std::string& medium = "poppy_seeds_loose",
                   const std::string& surface = "bed") {
  std::string c;
  if (!medium.empty()) c += "<config key=\"medium\" value=\"" + medium + "\"/>";
  if (!surface.empty()) c += "<config key=\"surface\" value=\"" + surface + "\"/>";
  return c + extra;
}

struct BadCase {
  const char* name;
  std::string config;
  std::string bodies;
  std::vector<std::string> expect;  // substrings of the error, beyond the instance name
};

std::vector<BadCase> Cases() {
  const std::string kv = "<config key=\"";
  const auto key = [&](const std::string& k, const std::string& v) {
    return kv + k + "\" value=\"" + v + "\"/>";
  };
  return {
      {"unknown_preset",
       Config("", "gravel"),
       kPlate,
       {"'medium'", "'gravel'", "accepted", "poppy_seeds", "glass_beads_3mm"}},
      {"missing_medium", Config("", ""), kPlate, {"'medium'", "missing", "poppy_seeds"}},
      {"unknown_model",
       Config(key("model", "dem")),
       kPlate,
       {"'model'", "'dem'", "yield, rft, rft3d"}},
      {"key_of_another_model",
       Config(key("model", "rft") + key("alpha_p", "3e5")),
       kPlate,
       {"'alpha_p'", "'3e5'", "not used by model 'rft'", "zeta"}},
      {"yield_refuses_rft_key",
       Config(key("zeta", "3e5")),
       kPlate,
       {"'zeta'", "not used by model 'yield'", "alpha_p"}},
      {"density_without_dynamic_term",
       Config(key("model", "rft3d") + key("density", "1500")),
       kPlate,
       {"'density'", "'1500'", "dynamic_lambda > 0"}},
      {"negative_dynamic_lambda",
       Config(key("model", "rft") + key("dynamic_lambda", "-1")),
       kPlate,
       {"'dynamic_lambda'", "'-1'", ">= 0"}},
      {"critical_density_alone",
       Config(key("model", "rft3d") + key("critical_density", "638")),
       kPlate,
       {"'critical_density'", "'638'", "together"}},
      {"internal_friction_out_of_range",
       Config(key("model", "rft3d") + key("critical_density", "638") +
              key("internal_friction", "5")),
       kPlate,
       {"'internal_friction'", "'5'", "(0, 2]"}},
      {"static_support_not_boolean",
       Config(key("static_support", "maybe")),
       kPlate,
       {"'static_support'", "'maybe'", "true or false"}},
      {"negative_yield_displacement",
       Config(key("yield_displacement", "-1e-4")),
       kPlate,
       {"'yield_displacement'", "'-1e-4'", "> 0"}},
      {"yield_displacement_without_support",
       Config(key("static_support", "false") + key("yield_displacement", "1e-4")),
       kPlate,
       {"'yield_displacement'", "static_support true"}},
      {"unparsable_zeta",
       Config(key("model", "rft") + key("zeta", "1e5N")),
       kPlate,
       {"'zeta'", "'1e5N'", "not a number"}},
      {"unparsable_phi",
       Config(key("phi", "0.6x"), "poppy_seeds"),
       kPlate,
       {"'phi'", "'0.6x'", "not a number", "[0.58, 0.64]"}},
      {"phi_out_of_range",
       Config(key("phi", "0.70"), "poppy_seeds"),
       kPlate,
       {"'phi'", "'0.70'", "out of range", "[0.58, 0.64]"}},
      {"phi_missing", Config("", "poppy_seeds"), kPlate, {"'phi'", "missing", "[0.58, 0.64]"}},
      {"phi_for_fixed_medium",
       Config(key("phi", "0.6"), "glass_beads_3mm"),
       kPlate,
       {"'phi'", "'0.6'", "not used", "poppy_seeds"}},
      {"negative_element_size",
       Config(key("element_size", "-0.01")),
       kPlate,
       {"'element_size'", "'-0.01'", "out of range", "> 0"}},
      {"element_size_too_fine",
       Config(key("element_size", "1e-5")),
       kPlate,
       {"'element_size'", "'1e-5'", "too fine"}},
      {"zero_regularization_speed",
       Config(key("regularization_speed", "0")),
       kPlate,
       {"'regularization_speed'", "'0'", "> 0"}},
      {"nan_alpha_p",
       Config(key("alpha_p", "nan")),
       kPlate,
       {"'alpha_p'", "'nan'", "not a number"}},
      {"negative_alpha_d", Config(key("alpha_d", "-3")), kPlate, {"'alpha_d'", "'-3'", "> 0"}},
      {"negative_friction",
       Config(key("friction", "-0.1")),
       kPlate,
       {"'friction'", "'-0.1'", ">= 0"}},
      {"unknown_geom",
       Config(key("geoms", "plate nosuchgeom")),
       kPlate,
       {"'geoms'", "'nosuchgeom'", "not a geom"}},
      {"unknown_body",
       Config(key("bodies", "ghost")),
       kPlate,
       {"'bodies'", "'ghost'", "not a body"}},
      {"tagged_plane",
       Config(key("geoms", "bed")),
       kPlate,
       {"geom 'bed'", "plane", "accepted types"}},
      {"missing_surface", Config("", "poppy_seeds_loose", ""), kPlate, {"'surface'", "missing"}},
      {"surface_unknown_name",
       Config("", "poppy_seeds_loose", "sea"),
       kPlate,
       {"'surface'", "'sea'", "neither a number nor a geom name"}},
      {"surface_not_a_plane",
       Config("", "poppy_seeds_loose", "other"),
       kPlate,
       {"'surface'", "'other'", "sphere geom, not a plane"}},
      {"surface_ambiguous",
       Config("", "poppy_seeds_loose", "0.25"),
       std::string(kPlate) + R"(<geom name="0.25" type="plane" size="1 1 0.1" pos="0 0 -1"/>)",
       {"'surface'", "'0.25'", "ambiguous"}},
      {"surface_tilted",
       Config("", "poppy_seeds_loose", "slope"),
       std::string(kPlate) +
           R"(<geom name="slope" type="plane" size="1 1 0.1" euler="0.3 0 0" contype="0"
                    conaffinity="0"/>)",
       {"'surface'", "'slope'", "not horizontal"}},
      {"collides_with_surface",
       Config("", "poppy_seeds_loose", "rigid"),
       std::string(kPlate) + R"(<geom name="rigid" type="plane" size="1 1 0.1" pos="0 0 -0.2"/>)",
       {"geom 'plate'", "collides with the surface plane 'rigid'", "contype=\"0\""}},
      {"nothing_tagged",
       Config(""),
       R"(<body name="plate" pos="0 0 0.1"><joint type="slide" axis="0 0 1"/>
            <geom type="box" size="0.02 0.02 0.002" mass="0.1"/></body>)",
       {"no geom is tagged", "<plugin instance=\"bed\"/>"}},
      // Medium memory and dilatancy (memory_config.cc).
      {"memory_not_boolean",
       Config(key("phi", "0.6") + key("memory", "yes"), "poppy_seeds"),
       kPlate,
       {"'memory'", "'yes'", "true or false"}},
      {"memory_extent_missing",
       Config(key("phi", "0.6") + key("memory", "true"), "poppy_seeds"),
       kPlate,
       {"'memory_extent'", "missing", "x_min x_max y_min y_max"}},
      {"memory_extent_three_numbers",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "0 1 2"),
              "poppy_seeds"),
       kPlate,
       {"'memory_extent'", "'0 1 2'", "four numbers"}},
      {"memory_extent_reversed",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "1 0 -1 1"),
              "poppy_seeds"),
       kPlate,
       {"'memory_extent'", "'1 0 -1 1'", "x_max > x_min"}},
      {"negative_memory_cell",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_cell", "-0.01"),
              "poppy_seeds"),
       kPlate,
       {"'memory_cell'", "'-0.01'", "> 0"}},
      {"memory_cell_too_fine",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_cell", "1e-4"),
              "poppy_seeds"),
       kPlate,
       {"'memory_cell'", "'1e-4'", "too fine"}},
      {"memory_loosening_above_phi",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_loosening", "0.7"),
              "poppy_seeds"),
       kPlate,
       {"'memory_loosening'", "'0.7'", "out of range", "at most the bed's phi"}},
      {"zero_memory_gain",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_gain", "0"),
              "poppy_seeds"),
       kPlate,
       {"'memory_gain'", "'0'", "> 0"}},
      {"negative_memory_relax_time",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_relax_time", "-1"),
              "poppy_seeds"),
       kPlate,
       {"'memory_relax_time'", "'-1'", "a time > 0"}},
      {"negative_memory_hold",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_hold", "-0.1"),
              "poppy_seeds"),
       kPlate,
       {"'memory_hold'", "'-0.1'", ">= 0"}},
      {"unparsable_memory_spread",
       Config(key("phi", "0.6") + key("memory", "true") + key("memory_extent", "-1 1 -1 1") +
                  key("memory_spread", "one"),
              "poppy_seeds"),
       kPlate,
       {"'memory_spread'", "'one'", "not a number"}},
      {"memory_key_without_memory",
       Config(key("phi", "0.6") + key("memory_cell", "0.01"), "poppy_seeds"),
       kPlate,
       {"'memory_cell'", "memory true", "not used"}},
      {"memory_on_one_state_medium",
       Config(key("memory", "true") + key("memory_extent", "-1 1 -1 1")),
       kPlate,
       {"'memory'", "depend on phi", "poppy_seeds_loose", "one packing state"}},
      {"dilatancy_not_boolean",
       Config(key("phi", "0.6") + key("dilatancy", "1"), "poppy_seeds"),
       kPlate,
       {"'dilatancy'", "'1'", "true or false"}},
      {"critical_phi_out_of_range",
       Config(key("phi", "0.6") + key("dilatancy", "true") + key("critical_phi", "1.5"),
              "poppy_seeds"),
       kPlate,
       {"'critical_phi'", "'1.5'", "(0, 1)"}},
      {"negative_dilatancy_amplitude",
       Config(key("phi", "0.6") + key("dilatancy", "true") + key("dilatancy_amplitude", "-2"),
              "poppy_seeds"),
       kPlate,
       {"'dilatancy_amplitude'", "'-2'", ">= 0"}},
      {"zero_dilatancy_period",
       Config(key("phi", "0.6") + key("dilatancy", "true") + key("dilatancy_period", "0"),
              "poppy_seeds"),
       kPlate,
       {"'dilatancy_period'", "'0'", "> 0"}},
      {"dilatancy_key_without_dilatancy",
       Config(key("phi", "0.6") + key("critical_phi", "0.6"), "poppy_seeds"),
       kPlate,
       {"'critical_phi'", "dilatancy true", "not used"}},
      {"dilatancy_on_one_state_medium",
       Config(key("dilatancy", "true")),
       kPlate,
       {"'dilatancy'", "depend on phi", "one packing state"}},
  };
}

// A plane on a moving body is refused by MuJoCo itself ("plane only allowed in static bodies");
// the plugin's own check for it stays as a guard.

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, FailsToLoadWithOneClearMessage) {
  const BadCase& c = GetParam();
  std::string error;
  mjModel* m = LoadXml(Scene(c.config, c.bodies), &error);
  EXPECT_EQ(m, nullptr) << "model loaded although the input is bad";
  if (m) mj_deleteModel(m);
  EXPECT_NE(error.find("terradyn.granular instance 'bed'"), std::string::npos) << error;
  for (const std::string& s : c.expect) {
    EXPECT_NE(error.find(s), std::string::npos) << "missing '" << s << "' in: " << error;
  }
  // One message: the instance is named once.
  const std::string tag = "terradyn.granular instance";
  EXPECT_EQ(error.find(tag), error.rfind(tag)) << error;
}

INSTANTIATE_TEST_SUITE_P(AllCases, BadInput, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<BadCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(BadInputMuJoCo, UnknownConfigKeyIsRejectedByMuJoCo) {
  std::string error;
  mjModel* m = LoadXml(Scene(Config("<config key=\"stiffness\" value=\"1\"/>"), kPlate), &error);
  EXPECT_EQ(m, nullptr);
  if (m) mj_deleteModel(m);
  EXPECT_NE(error.find("stiffness"), std::string::npos) << error;
}

TEST(BadInputMuJoCo, GoodConfigLoads) {
  std::string error;
  mjModel* m = LoadXml(Scene(Config(""), kPlate), &error);
  ASSERT_NE(m, nullptr) << error;
  mj_deleteModel(m);
}

}  // namespace
}  // namespace terradyn::testing
