# bfree_io: file outputs shared by the CLI and (later) the viewer.
add_library(bfree_io STATIC
  io/atomic_file.cpp
  io/obj_export.cpp
  io/report.cpp)
target_link_libraries(bfree_io PUBLIC bfree_core nlohmann_json::nlohmann_json)

add_executable(bfree
  cli/main.cpp
  cli/args.cpp
  cli/cmd_info.cpp
  cli/cmd_param.cpp
  cli/cmd_metrics.cpp
  cli/cmd_cut.cpp
  cli/table.cpp
  cli/input.cpp)
target_link_libraries(bfree PRIVATE bfree_io)
