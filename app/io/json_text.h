#pragma once
// JSON text that never throws on the strings it carries: a path in a report may be any bytes
// (a file name that is not UTF-8 had aborted the CLI), so invalid UTF-8 becomes U+FFFD.
#include <string>

#include <nlohmann/json.hpp>

namespace bfree {

inline std::string json_text(const nlohmann::json& j, int indent = -1) {
    return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace bfree
