// Library constructor: registers the plugins of libterradyn when the library is loaded
// (mj_loadPluginLibrary from C/C++, mujoco.mj_loadPluginLibrary from Python, or linking).

#include <mujoco/mjplugin.h>

#include "plugin/granular/granular.h"

mjPLUGIN_LIB_INIT(terradyn) { terradyn::Granular::RegisterPlugin(); }
