#pragma once
#include <string>

namespace bfree::test {
std::string data_path(const std::string& name);  // tests/data/<name>
std::string asset_path(const std::string& name); // assets/<name>
std::string temp_dir();                          // a fresh directory for this test
struct CliResult {
    int code;
    std::string out, err;
};
CliResult run_cli(const std::string& args);      // runs the bfree binary
}  // namespace bfree::test
