#include "app/cli/args.h"

#include <charconv>
#include <cmath>

namespace bfree::cli {

std::string Args::get(const std::string& name, const std::string& fallback) const {
    auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
}

int Args::integer(const std::string& name, int fallback, int minimum) const {
    if (!values.count(name)) return fallback;
    const std::string& text = values.at(name);
    int v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size() || v < minimum)
        throw UsageError(name + " needs an integer >= " + std::to_string(minimum) + ", got '" + text + "'");
    return v;
}

double Args::positive(const std::string& name, double fallback) const {
    if (!values.count(name)) return fallback;
    const std::string& text = values.at(name);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v) || v <= 0)
        throw UsageError(name + " needs a positive number, got '" + text + "'");
    return v;
}

std::string Args::choice(const std::string& name, const std::vector<std::string>& allowed) const {
    const std::string v = get(name, allowed.front());
    for (const auto& a : allowed)
        if (a == v) return v;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
    throw UsageError(name + " must be one of " + list + ", got '" + v + "'");
}

Args parse_args(int argc, char** argv, int first, const std::set<std::string>& with_value,
                const std::set<std::string>& flags) {
    Args args;
    for (int i = first; i < argc; ++i) {
        const std::string a = argv[i];
        if (with_value.count(a)) {
            if (i + 1 >= argc) throw UsageError(a + " needs a value");
            // `--repair-from -o out.obj` would take -o as the value and then complain of an
            // extra MESH: say what is missing instead.
            const std::string next = argv[i + 1];
            if (with_value.count(next) || flags.count(next))
                throw UsageError(a + " needs a value, but '" + next + "' follows it");
            if (next.empty()) throw UsageError(a + " needs a value, got ''");
            // Given twice, one of them would be dropped without a word (a bad first --cut ignored).
            if (args.values.count(a)) throw UsageError(a + " given twice");
            args.values[a] = argv[++i];
        } else if (flags.count(a)) {
            if (args.flags.count(a)) throw UsageError(a + " given twice");
            args.flags.insert(a);
        } else if (a.size() > 1 && a[0] == '-') {
            throw UsageError("unknown option '" + a + "'");
        } else {
            if (a.empty()) throw UsageError("an empty argument where a file name belongs");
            args.positional.push_back(a);
        }
    }
    return args;
}

}  // namespace bfree::cli
