# Stability on stiff and extreme cases (issue #5): loads libterradyn with mj_loadPluginLibrary
# from TERRADYN_PLUGIN, like the plugin tests, and shares their helpers.
find_package(Threads REQUIRED)
add_executable(stability_test stability_test.cc ${PROJECT_SOURCE_DIR}/tests/plugin/test_util.cc)
target_link_libraries(stability_test PRIVATE terradyn::mujoco GTest::gtest_main Threads::Threads)
target_include_directories(stability_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(stability_test terradyn)
gtest_discover_tests(stability_test TEST_PREFIX stability.
  PROPERTIES ENVIRONMENT "TERRADYN_PLUGIN=$<TARGET_FILE:terradyn>")

# Passivity (issue #13): the cases that put energy into bodies before the passivity rule.
add_executable(passivity_test passivity_test.cc ${PROJECT_SOURCE_DIR}/tests/plugin/test_util.cc)
target_link_libraries(passivity_test PRIVATE terradyn::mujoco GTest::gtest_main)
target_include_directories(passivity_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(passivity_test terradyn)
gtest_discover_tests(passivity_test TEST_PREFIX passivity.
  PROPERTIES ENVIRONMENT "TERRADYN_PLUGIN=$<TARGET_FILE:terradyn>")

# Property tests of passivity: seeded random undriven systems (TERRADYN_PROPERTY_CASES).
add_executable(property_test property_test.cc ${PROJECT_SOURCE_DIR}/tests/plugin/test_util.cc)
target_link_libraries(property_test PRIVATE terradyn::mujoco GTest::gtest_main)
target_include_directories(property_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(property_test terradyn)
gtest_discover_tests(property_test TEST_PREFIX property.
  PROPERTIES ENVIRONMENT "TERRADYN_PLUGIN=$<TARGET_FILE:terradyn>")
