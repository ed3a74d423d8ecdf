#include "core/error.h"

namespace bfree {

std::string quoted_excerpt(std::string_view text) {
    constexpr size_t kLength = 40;
    size_t odd = 0;
    for (unsigned char c : text) odd += c < 0x20 || c > 0x7e;
    if (2 * odd > text.size()) return "binary data";
    std::string out;
    for (unsigned char c : text.substr(0, kLength)) out += c < 0x20 || c > 0x7e ? '?' : char(c);
    return "'" + out + (text.size() > kLength ? "...'" : "'");
}

}  // namespace bfree
