// core/ must stay free of GL, windowing, UI and file-format libraries (DESIGN.md layering).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

TEST(Layering, CoreIncludesNoGlImguiGlfwTinygltfOrStb) {
    const std::regex forbidden(R"(#\s*include\s*[<"](GL/|GLFW|imgui|epoxy|tiny_gltf|stb|glm))");
    int files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(std::string(BFREE_SOURCE_DIR) + "/core")) {
        if (!entry.is_regular_file()) continue;
        ++files;
        std::ifstream in(entry.path());
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            EXPECT_FALSE(std::regex_search(line, forbidden)) << entry.path() << ":" << n << ": " << line;
        }
    }
    EXPECT_GT(files, 20);
}
