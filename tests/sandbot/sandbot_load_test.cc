// scenes/sandbot.xml and models/sandbot.xml load the way users load them: the plugin library with
// mj_loadPluginLibrary (from $TERRADYN_PLUGIN), then mj_loadXML on the files in the source tree
// ($TERRADYN_ROOT, by default the source tree it was built from). This binary does not link
// libterradyn.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace {

std::string Root() {
  const char* root = std::getenv("TERRADYN_ROOT");
  return root ? root : TERRADYN_SOURCE_DIR;
}

void LoadPlugin() {
  static bool loaded = false;
  if (loaded) return;
  const char* path = std::getenv("TERRADYN_PLUGIN");
  ASSERT_NE(path, nullptr) << "set TERRADYN_PLUGIN to the path of libterradyn.so";
  mj_loadPluginLibrary(path);
  loaded = true;
}

TEST(SandbotFiles, SceneLoadsWithTheLibraryAndStepsFinite) {
  LoadPlugin();
  char error[1000] = "";
  const std::string path = Root() + "/scenes/sandbot.xml";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nplugin, 1);
  EXPECT_EQ(m->nu, 6);
  mjData* d = mj_makeData(m);
  // Drop the robot onto the bed with the servos holding the legs: it settles, finitely.
  for (int i = 0; i < 500; ++i) mj_step(m, d);
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i])) << i;
  EXPECT_LT(d->qpos[2], 0.08) << "it fell onto the bed";
  EXPECT_GT(d->qpos[2], -0.05) << "the grains hold it";
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST(SandbotFiles, ModelLoadsAloneWithoutThePlugin) {
  char error[1000] = "";
  const std::string path = Root() + "/models/sandbot.xml";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->nplugin, 0);
  mj_deleteModel(m);
}

}  // namespace
