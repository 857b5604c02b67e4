# Horizontal drag (seed paper Fig. 1D) and wedge heads (Fig. 5A): the rig as a library (the tests
# link it too) and the app.
add_library(terradyn_drag_lib STATIC drag_rig.cc)
target_link_libraries(terradyn_drag_lib PUBLIC terradyn_app terradyn)

add_executable(terradyn_drag drag.cc)
target_link_libraries(terradyn_drag PRIVATE terradyn_drag_lib terradyn_render)
