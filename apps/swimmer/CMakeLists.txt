# The sand-swimming robot (seed paper Figs. 3 and 5B): the model generator and swim measurement as
# a library (the tests and other apps link it), and the app.
add_library(terradyn_swimmer_lib STATIC swimmer_model.cc)
target_link_libraries(terradyn_swimmer_lib PUBLIC terradyn_app terradyn)

add_executable(terradyn_swimmer swimmer.cc)
target_link_libraries(terradyn_swimmer PRIVATE terradyn_swimmer_lib terradyn_render)
