#include "tests/test_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bfree::test {

std::string data_path(const std::string& name) { return std::string(BFREE_SOURCE_DIR) + "/tests/data/" + name; }
std::string asset_path(const std::string& name) { return std::string(BFREE_SOURCE_DIR) + "/assets/" + name; }

std::string temp_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string dir = (std::filesystem::temp_directory_path() / "bfree_tests" /
                       (std::string(info->test_suite_name()) + "." + info->name())).string();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

static std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

CliResult run_cli(const std::string& args) {
    const std::string dir = temp_dir() + "_cli";
    std::filesystem::create_directories(dir);
    const std::string cmd = std::string(BFREE_CLI) + " " + args + " >" + dir + "/out 2>" + dir + "/err";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir + "/out"), slurp(dir + "/err")};
}

}  // namespace bfree::test
