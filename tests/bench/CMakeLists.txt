# bfree_bench: Google Benchmark cases for speed targets (built by default, not run by ctest).
find_package(benchmark REQUIRED)
add_executable(bfree_bench bench_main.cpp)
target_link_libraries(bfree_bench PRIVATE bfree_core bfree_allocator benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(bfree_bench PRIVATE BFREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BFREE_CLI="$<TARGET_FILE:bfree>")
add_dependencies(bfree_bench bfree)
