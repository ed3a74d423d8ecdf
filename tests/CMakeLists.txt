find_package(GTest REQUIRED CONFIG)
include(GoogleTest)
file(GLOB BFREE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(bfree_tests ${BFREE_TEST_SOURCES} test_util.cpp)
# OpenMP for serial_openmp_test's own parallel regions.
find_package(OpenMP REQUIRED)
target_link_libraries(bfree_tests PRIVATE bfree_io bfree_allocator GTest::gtest_main OpenMP::OpenMP_CXX)
target_compile_definitions(bfree_tests PRIVATE
  BFREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BFREE_CLI="$<TARGET_FILE:bfree>"
  BFREE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(bfree_tests bfree)
gtest_discover_tests(bfree_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Where part of the GUI suite cannot run (a package missing), one test fails and says what
# is missing, so the suite does not shrink unnoticed. -DBFREE_BUILD_VIEWER=OFF builds without it.
function(bfree_gui_suite_incomplete what)
  add_test(NAME gui_suite_complete COMMAND sh -c "echo 'GUI tests left out: ${what}' >&2; exit 1")
endfunction()

# GUI tests under Xvfb, only where the viewer is built (BFREE_BUILD_VIEWER and its packages).
if(TARGET bfree-view)
  add_subdirectory(gui)
elseif(BFREE_BUILD_VIEWER)
  bfree_gui_suite_incomplete("bfree-view is not built (libglfw3-dev, libglm-dev, libimgui-dev, libstb-dev, libepoxy-dev)")
endif()
