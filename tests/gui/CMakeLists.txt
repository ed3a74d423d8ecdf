# GUI tests: bfree-view under Xvfb (Mesa llvmpipe), screenshots checked pixel by pixel.
# Included from tests/CMakeLists.txt only when the bfree-view target exists.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GUI_TEST_STB REQUIRED IMPORTED_TARGET stb)
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)

add_executable(png_check png_check.cpp)
target_link_libraries(png_check PRIVATE PkgConfig::GUI_TEST_STB)

# The cut tool's ray picking, as a plain unit test (no display needed).
find_package(GTest REQUIRED CONFIG)
find_package(glm CONFIG REQUIRED)
add_executable(bfree_picker_tests picker_test.cpp ${PROJECT_SOURCE_DIR}/app/viewer/picker.cpp)
target_link_libraries(bfree_picker_tests PRIVATE bfree_core glm::glm GTest::gtest_main)
target_compile_definitions(bfree_picker_tests PRIVATE BFREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(bfree_picker_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

if(NOT XVFB_RUN)
  message(STATUS "GUI tests skipped: xvfb-run not found (apt-get install xvfb xauth)")
  bfree_gui_suite_incomplete("xvfb-run not found (apt-get install xvfb xauth)")
  return()
endif()

set(BFREE_GUI_CASES checker unused_far_vertex heatmap_qc heatmap_qc_log heatmap_area flips_pig fault_marks closed_mesh_shown repair_pig repair_settings repair_fallback autocut_holes autocut_holes_fold annulus_cut panes_differ colorbar cut_script bad_input
    one_pane_uv export reimport file_map open_replaces_drawing write_guards stage_currency hover_check drop_files outdated_cut options_during_run wireframe_dense extreme_scale small_window)
if(XDOTOOL)
  list(APPEND BFREE_GUI_CASES xdotool_pick_run xdotool_open_typed xdotool_open_browse xdotool_fault_hover xdotool_short_tap xdotool_export_button xdotool_replace_confirm)
else()
  bfree_gui_suite_incomplete("the real-input cases: xdotool not found (apt-get install xdotool)")
endif()
foreach(case IN LISTS BFREE_GUI_CASES)
  add_test(NAME gui_${case}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gui_test.sh ${case})
  set_tests_properties(gui_${case} PROPERTIES
    TIMEOUT 150
    # One X server and llvmpipe at a time: parallel GUI runs only slow each other down.
    RESOURCE_LOCK bfree_gui
    ENVIRONMENT "BFREE_VIEW=$<TARGET_FILE:bfree-view>;BFREE_CLI=$<TARGET_FILE:bfree>;PNG_CHECK=$<TARGET_FILE:png_check>;BFREE_SOURCE_DIR=${PROJECT_SOURCE_DIR};GUI_OUT=${CMAKE_CURRENT_BINARY_DIR}/out;ASAN_OPTIONS=detect_leaks=0")
endforeach()
