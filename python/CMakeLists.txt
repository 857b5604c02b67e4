# The Python package terradyn (TERRADYN_PACKAGE, built by scikit-build-core from pyproject.toml):
# python/terradyn's modules are added by scikit-build-core (wheel.packages); this installs next to
# them the plugin library, the mujoco version it was built against, and the scenes and models.
if(NOT TERRADYN_MUJOCO_PY_VERSION)
  message(FATAL_ERROR "terradyn: the Python package is built against a mujoco wheel "
                      "(TERRADYN_PYTHON), not MUJOCO_DIR or mujoco_DIR")
endif()
set(TERRADYN_BUILT_MUJOCO "${TERRADYN_MUJOCO_PY_VERSION}")
configure_file(_build.py.in "${CMAKE_CURRENT_BINARY_DIR}/_build.py" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/_build.py" DESTINATION terradyn)
install(TARGETS terradyn LIBRARY DESTINATION terradyn)
file(GLOB _scenes "${PROJECT_SOURCE_DIR}/scenes/*.xml")
install(FILES ${_scenes} DESTINATION terradyn/scenes)
install(FILES "${PROJECT_SOURCE_DIR}/models/sandbot.xml" DESTINATION terradyn/models)
