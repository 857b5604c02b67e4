# The generic runner: any scene, held controls, optional rendering.
add_executable(terradyn_run run.cc)
target_link_libraries(terradyn_run PRIVATE terradyn_render terradyn_app)
