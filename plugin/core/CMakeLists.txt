# The physics core: media, force laws, surface elements. Plain C++ and Eigen, no MuJoCo.
add_library(terradyn_core STATIC
  force_law.cc
  geom_force.cc
  medium.cc
  medium_memory.cc
  surface_elements.cc
  rft3d_law.cc
  rft_law.cc
  shear_band.cc
  static_support.cc
  yield_law.cc)
target_include_directories(terradyn_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(terradyn_core PUBLIC Eigen3::Eigen)
