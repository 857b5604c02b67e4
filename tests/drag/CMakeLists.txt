# The drag rig (Fig. 1D plate, Fig. 5A wedges) linked with the app's library, and the app's
# handling of bad options.
add_executable(drag_test drag_test.cc)
target_link_libraries(drag_test PRIVATE terradyn_drag_lib GTest::gtest_main)
gtest_discover_tests(drag_test TEST_PREFIX drag.)

add_test(NAME drag.app_phi COMMAND terradyn_drag --phis 0.58,0.62 --distance 0.02
         --out ${CMAKE_CURRENT_BINARY_DIR}/app)
set_tests_properties(drag.app_phi PROPERTIES PASS_REGULAR_EXPRESSION "0.620 +9.93")
foreach(bad "--mode;fast" "--model;bogus" "--alphas;10,200;--mode;alpha" "--phis;0.7"
            "--width;-1" "--shape;cone")
  string(REPLACE ";" "_" name "${bad}")
  add_test(NAME drag.bad_option_${name} COMMAND terradyn_drag ${bad} --distance 0.01
           --out ${CMAKE_CURRENT_BINARY_DIR}/bad)
  set_tests_properties(drag.bad_option_${name} PROPERTIES WILL_FAIL TRUE)
endforeach()
