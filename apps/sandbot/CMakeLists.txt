# SandBot on poppy seeds (seed paper Fig. 2B): the clock, walking and sweep code as a library (the
# tests link it too), with the default scene and the robot model embedded, and the app.
add_library(terradyn_sandbot_lib STATIC sandbot_clock.cc sandbot_walk.cc sandbot_sweep.cc)
terradyn_embed(terradyn_sandbot_lib kSandbotScene ${PROJECT_SOURCE_DIR}/scenes/sandbot.xml)
terradyn_embed(terradyn_sandbot_lib kSandbotModel ${PROJECT_SOURCE_DIR}/models/sandbot.xml)
find_package(Threads REQUIRED)
target_link_libraries(terradyn_sandbot_lib PUBLIC terradyn_app terradyn Threads::Threads)

add_executable(terradyn_sandbot sandbot.cc)
target_link_libraries(terradyn_sandbot PRIVATE terradyn_sandbot_lib terradyn_render)
