#include "core/mesh/weld.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>

namespace bfree {

std::size_t PositionWelder::Hash::operator()(const std::array<double, 3>& p) const {
    std::size_t h = 0;
    for (double c : p) {
        std::uint64_t bits;
        std::memcpy(&bits, &c, sizeof bits);
        h = h * 1000003u ^ std::hash<std::uint64_t>()(bits);
    }
    return h;
}

int PositionWelder::add(std::array<double, 3> p) {
    // NaN equals nothing: a vertex of its own, kept out of the map (10K of them in one bucket
    // had made a file of NaNs take seconds to refuse).
    if (!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]))) {
        positions_.push_back(p);
        return int(positions_.size()) - 1;
    }
    for (double& c : p) c += 0.0;  // -0 + 0 is +0: one key for both
    const auto [it, inserted] = index_.try_emplace(p, int(positions_.size()));
    if (inserted) positions_.push_back(p);
    return it->second;
}

}  // namespace bfree
