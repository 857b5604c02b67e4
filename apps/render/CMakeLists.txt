# terradyn_render: off-screen rendering through EGL (no X, no window) for the headless apps:
# stills, PNG frames, MP4 through ffmpeg. libmujoco looks its OpenGL functions up at run time in
# the EGL library loaded here.
find_package(OpenGL COMPONENTS EGL)
if(TARGET OpenGL::EGL)
  set(TERRADYN_EGL OpenGL::EGL)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TERRADYN_EGL_PC REQUIRED IMPORTED_TARGET egl)
  set(TERRADYN_EGL PkgConfig::TERRADYN_EGL_PC)
endif()
find_package(ZLIB REQUIRED)

add_library(terradyn_render STATIC egl_context.cc renderer.cc)
target_link_libraries(terradyn_render PUBLIC terradyn::mujoco ${TERRADYN_EGL} ZLIB::ZLIB)
target_include_directories(terradyn_render PUBLIC ${PROJECT_SOURCE_DIR})

# Frame rate of the renderer on the penetration scene (docs/performance.md).
add_executable(terradyn_render_benchmark render_benchmark.cc)
terradyn_embed(terradyn_render_benchmark kPenetrationScene ${PROJECT_SOURCE_DIR}/scenes/penetration.xml)
target_link_libraries(terradyn_render_benchmark PRIVATE terradyn terradyn_app terradyn_render)
