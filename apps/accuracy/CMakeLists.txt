# Error against run time per scene family, and the measured largest stable time step (issue #5).
add_executable(terradyn_accuracy accuracy.cc)
target_link_libraries(terradyn_accuracy PRIVATE terradyn_sandbot_lib terradyn_swimmer_lib terradyn_app
                      terradyn)

# The plugin's cost as ratios in one run: SandBot and the swimmer with / without, culling, scaling, memory.
add_executable(terradyn_performance performance.cc)
target_link_libraries(terradyn_performance PRIVATE terradyn_sandbot_lib terradyn_swimmer_lib
                      terradyn_app terradyn)
