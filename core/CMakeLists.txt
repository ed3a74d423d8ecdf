# bfree_core: geometry only. No GL, ImGui, GLFW, tinygltf or stb (checked by a test).
file(GLOB_RECURSE BFREE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bfree_core STATIC ${BFREE_CORE_SOURCES})
target_include_directories(bfree_core PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(bfree_core SYSTEM PUBLIC ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(bfree_core PUBLIC Eigen3::Eigen OpenMeshCore
  ${CHOLMOD_LIBRARY} ${UMFPACK_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})
target_compile_definitions(bfree_core PUBLIC _USE_MATH_DEFINES)
# Per-face loops run on all cores; each face is independent, so results equal the serial ones.
find_package(OpenMP REQUIRED)
# The SCAF scaffold's constrained Delaunay triangulation (core/repair/scaffold.cpp); header-only.
find_package(CGAL REQUIRED)
target_link_libraries(bfree_core PRIVATE CGAL::CGAL)
target_link_libraries(bfree_core PRIVATE OpenMP::OpenMP_CXX)
