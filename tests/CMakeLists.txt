find_package(GTest REQUIRED)
include(GoogleTest)

add_subdirectory(core)
add_subdirectory(reference)
add_subdirectory(plugin)
if(TERRADYN_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# Test folders with their own CMakeLists (robots, rendering).
foreach(test_dir sandbot render urdf stability drag swimmer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${test_dir}/CMakeLists.txt)
    add_subdirectory(${test_dir})
  endif()
endforeach()

# Python: the plugin loads with mujoco.mj_loadPluginLibrary into the pinned wheel's MuJoCo.
add_test(NAME python.plugin
         COMMAND ${TERRADYN_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python.plugin PROPERTIES
  ENVIRONMENT "TERRADYN_PLUGIN=$<TARGET_FILE:terradyn>;TERRADYN_ROOT=${PROJECT_SOURCE_DIR}")

# Style: every tracked C++ file is clang-formatted (Google style, 100 columns).
add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)

# The generic runner: any scene steps; bad input exits non-zero.
if(TARGET terradyn_run)
  add_test(NAME apps.run_scene COMMAND terradyn_run --scene ${PROJECT_SOURCE_DIR}/scenes/penetration.xml
           --ctrl -0.01 --duration 0.5)
  set_tests_properties(apps.run_scene PROPERTIES PASS_REGULAR_EXPRESSION "net granular force")
  add_test(NAME apps.run_bad_ctrl COMMAND terradyn_run --scene ${PROJECT_SOURCE_DIR}/scenes/penetration.xml
           --ctrl "1 2")
  set_tests_properties(apps.run_bad_ctrl PROPERTIES WILL_FAIL TRUE)
endif()
