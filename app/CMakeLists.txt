# bfree_io: file outputs shared by the CLI and (later) the viewer.
# glTF/GLB import and export, OBJ+MTL+PNG, layout pictures, face CSV: tinygltf and stb
# (compiled Debian libraries: no *_IMPLEMENTATION defines anywhere).
find_package(TinyGLTF REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BFREE_STB REQUIRED IMPORTED_TARGET stb)
add_library(bfree_io STATIC
  io/atomic_file.cpp
  io/report.cpp
  io/checker_texture.cpp
  io/colormap.cpp
  io/export_file.cpp
  io/export_input.cpp
  io/face_csv.cpp
  io/file_set.cpp
  io/folder_listing.cpp
  io/gltf_export.cpp
  io/gltf_import.cpp
  io/heatmap.cpp
  io/image.cpp
  io/layout_png.cpp
  io/mesh_loader.cpp
  io/obj_mtl_export.cpp)
# Public: the tests read exported files back with tinygltf and stb directly.
target_link_libraries(bfree_io PUBLIC bfree_core nlohmann_json::nlohmann_json
  TinyGLTF::TinyGLTF PkgConfig::BFREE_STB)

# jemalloc on transparent huge pages for every executable (app/common/allocator.cpp says why).
find_library(JEMALLOC_LIBRARY jemalloc REQUIRED)
add_library(bfree_allocator INTERFACE)
target_sources(bfree_allocator INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common/allocator.cpp)
target_link_libraries(bfree_allocator INTERFACE ${JEMALLOC_LIBRARY})

add_executable(bfree
  cli/main.cpp
  cli/args.cpp
  cli/cmd_info.cpp
  cli/cmd_param.cpp
  cli/cmd_metrics.cpp
  cli/cmd_cut.cpp
  cli/table.cpp
  cli/input.cpp
  cli/outputs.cpp)
target_link_libraries(bfree PRIVATE bfree_io bfree_allocator)

# bfree-view: the desktop viewer (GLFW + OpenGL 3.3 core + Dear ImGui + GLM, loader libepoxy).
# Optional so that a machine without the GUI packages still builds the core, CLI and tests.
option(BFREE_BUILD_VIEWER "Build the bfree-view desktop viewer" ON)
if(BFREE_BUILD_VIEWER)
  find_package(glfw3 3.3 CONFIG QUIET)
  find_package(glm CONFIG QUIET)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
    pkg_check_modules(STB IMPORTED_TARGET stb)
    pkg_check_modules(EPOXY IMPORTED_TARGET epoxy)
  endif()
  if(glfw3_FOUND AND glm_FOUND AND IMGUI_FOUND AND STB_FOUND AND EPOXY_FOUND)
    add_library(bfree_render STATIC
      render/camera.cpp
      render/colormap.cpp
      render/gpu_mesh.cpp
      render/line_batch.cpp
      render/screenshot.cpp
      render/shader.cpp)
    target_link_libraries(bfree_render PUBLIC bfree_io glfw glm::glm PkgConfig::EPOXY PkgConfig::STB)
    target_compile_definitions(bfree_render PUBLIC GLFW_INCLUDE_NONE
      BFREE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders")
    target_include_directories(bfree_render PUBLIC ${PROJECT_SOURCE_DIR})

    add_executable(bfree-view
      viewer/main.cpp
      viewer/app.cpp
      viewer/app_script.cpp
      viewer/cut_editor.cpp
      viewer/document.cpp
      viewer/heatmap.cpp
      viewer/options.cpp
      viewer/panels.cpp
      viewer/pane_overlays.cpp
      viewer/sidebar.cpp
      viewer/stats_panel.cpp
      viewer/widgets.cpp
      viewer/picker.cpp
      viewer/pipeline_runner.cpp
      viewer/recent_files.cpp
      viewer/scene.cpp
      viewer/script.cpp
      viewer/seams.cpp)
    find_package(Threads REQUIRED)
    target_link_libraries(bfree-view PRIVATE bfree_io bfree_render bfree_allocator PkgConfig::IMGUI ${CMAKE_DL_LIBS} Threads::Threads)
    target_compile_definitions(bfree-view PRIVATE BFREE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
  else()
    message(STATUS "bfree-view skipped: needs libglfw3-dev, libglm-dev, libimgui-dev, libstb-dev, libepoxy-dev")
  endif()
endif()
