# URDF robots on granular ground: terradyn_urdf converts a URDF (read with urdfdom) into an MJCF
# scene with actuators, the bed and a terradyn.granular instance. The conversion is a library so
# that the tests can call it directly.
find_package(urdfdom REQUIRED)
add_library(terradyn_urdf_lib STATIC urdf_scene.cc)
target_link_libraries(terradyn_urdf_lib PUBLIC urdfdom::urdfdom_model terradyn::mujoco)
target_include_directories(terradyn_urdf_lib PUBLIC ${PROJECT_SOURCE_DIR})

# The app links libterradyn, so the plugin is registered when it checks the written scene.
add_executable(terradyn_urdf urdf.cc)
target_link_libraries(terradyn_urdf PRIVATE terradyn_urdf_lib terradyn)
