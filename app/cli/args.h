#pragma once
// A small argument parser: positionals, `--name value` options and `--flag`s.
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace bfree::cli {

// Wrong command-line usage: exit code 1.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct Args {
    std::vector<std::string> positional;
    std::map<std::string, std::string> values;
    std::set<std::string> flags;

    bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
    std::string get(const std::string& name, const std::string& fallback = "") const;
    // The integer value of `name` (whole argument, >= minimum), else UsageError.
    int integer(const std::string& name, int fallback, int minimum) const;
    // The number value of `name` (finite, > 0), else UsageError.
    double positive(const std::string& name, double fallback) const;
    // The value of `name` if it is one of `allowed`, else UsageError listing them.
    std::string choice(const std::string& name, const std::vector<std::string>& allowed) const;
};

// Parses argv[first..]. `with_value` options take the next argument; `flags` take none.
// Anything else starting with '-' is a UsageError.
Args parse_args(int argc, char** argv, int first, const std::set<std::string>& with_value,
                const std::set<std::string>& flags);

}  // namespace bfree::cli
