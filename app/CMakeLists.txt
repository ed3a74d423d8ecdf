# bfree_io: file outputs shared by the CLI and (later) the viewer.
# glTF/GLB import and export, OBJ+MTL+PNG, layout pictures, face CSV: tinygltf and stb
# (compiled Debian libraries: no *_IMPLEMENTATION defines anywhere).
find_package(TinyGLTF REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(BFREE_STB REQUIRED IMPORTED_TARGET stb)
add_library(bfree_io STATIC
  io/atomic_file.cpp
  io/obj_export.cpp
  io/report.cpp
  io/checker_texture.cpp
  io/export_file.cpp
  io/export_input.cpp
  io/face_csv.cpp
  io/file_set.cpp
  io/gltf_export.cpp
  io/gltf_import.cpp
  io/heatmap.cpp
  io/image.cpp
  io/layout_png.cpp
  io/mesh_loader.cpp
  io/obj_mtl_export.cpp)
target_link_libraries(bfree_io PUBLIC bfree_core nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF PkgConfig::BFREE_STB)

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
target_link_libraries(bfree PRIVATE bfree_io)
