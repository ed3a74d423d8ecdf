#pragma once
// Exact welding of equal positions, for formats that store a corner per triangle (STL, glTF):
// +0 and -0 are one position (writers emit both), and a non-finite one stays apart.
#include <array>
#include <cstddef>
#include <unordered_map>
#include <vector>

namespace bfree {

class PositionWelder {
  public:
    // The vertex at `p`: an earlier one at the same position, else a new one.
    int add(std::array<double, 3> p);
    // #V positions, in the order first added.
    const std::vector<std::array<double, 3>>& positions() const { return positions_; }

  private:
    struct Hash {
        std::size_t operator()(const std::array<double, 3>& p) const;
    };
    std::vector<std::array<double, 3>> positions_;
    std::unordered_map<std::array<double, 3>, int, Hash> index_;
};

}  // namespace bfree
