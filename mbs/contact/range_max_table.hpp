#pragma once
// Largest value over any index range [lo, hi] in O(1): the sparse table of the maxima over
// ranges of 2^l entries (Bender & Farach-Colton, "The LCA problem revisited", 2000), built
// once in O(n log n). The block bounds of the contact search (contact_region_search.cpp) take
// the rail's height and the wheel's height and slope over ranges of blocks with it instead of a
// loop over the blocks: the same maxima, exactly.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <span>
#include <vector>

namespace vti::mbs {

class RangeMaxTable {
 public:
  RangeMaxTable() = default;
  explicit RangeMaxTable(std::span<const double> values) : n_(values.size()) {
    levels_.emplace_back(values.begin(), values.end());
    for (std::size_t width = 2; width <= n_; width *= 2) {
      const auto& prev = levels_.back();
      std::vector<double> next(n_ - width + 1);
      for (std::size_t i = 0; i < next.size(); ++i) next[i] = std::max(prev[i], prev[i + width / 2]);
      levels_.push_back(std::move(next));
    }
  }
  bool empty() const { return n_ == 0; }
  // Largest of values[lo..hi], lo <= hi < size.
  double max(std::size_t lo, std::size_t hi) const {
    const std::size_t len = hi - lo + 1;
    const int l = static_cast<int>(std::bit_width(len)) - 1;
    const auto& v = levels_[l];
    return std::max(v[lo], v[hi + 1 - (std::size_t{1} << l)]);
  }

 private:
  std::size_t n_ = 0;
  std::vector<std::vector<double>> levels_;
};

}  // namespace vti::mbs
