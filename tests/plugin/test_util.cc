#include "tests/plugin/test_util.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <mutex>

namespace terradyn::testing {

void LoadPlugin() {
  static std::once_flag once;
  std::call_once(once, [] {
    const char* path = std::getenv("TERRADYN_PLUGIN");
    ASSERT_NE(path, nullptr) << "set TERRADYN_PLUGIN to the path of libterradyn.so";
    mj_loadPluginLibrary(path);
  });
}

mjModel* LoadXml(const std::string& xml, std::string* error) {
  LoadPlugin();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_addBufferVFS(&vfs, "scene.xml", xml.data(), static_cast<int>(xml.size()));
  char buffer[2048] = "";
  mjModel* m = mj_loadXML("scene.xml", &vfs, buffer, sizeof(buffer));
  mj_deleteVFS(&vfs);
  if (error) *error = buffer;
  return m;
}

std::string Scene(const std::string& config, const std::string& bodies, const std::string& option) {
  return R"(<mujoco>)" + option + R"(
  <extension><plugin plugin="terradyn.granular"><instance name="bed">)" +
         config + R"(</instance></plugin></extension>
  <worldbody>
    <geom name="bed" type="plane" size="1 1 0.01" contype="0" conaffinity="0"/>)" +
         bodies + R"(</worldbody></mujoco>)";
}

}  // namespace terradyn::testing
