#include "model/contact_history.hpp"

#include <algorithm>
#include <numeric>

namespace gr {

namespace {

bool any_nonzero(const std::vector<double>& v, size_t entry, int width) {
  for (int c = 0; c < width; ++c)
    if (v[entry * width + c] != 0.0) return true;
  return false;
}

void append(std::vector<double>& to, const std::vector<double>& from, size_t entry, int width) {
  to.insert(to.end(), from.begin() + static_cast<long>(entry * width), from.begin() + static_cast<long>((entry + 1) * width));
}

}  // namespace

ContactHistory ContactHistory::kept() const {
  ContactHistory k;
  k.width = width;
  if (width == 0) return k;
  std::vector<size_t> order(pair_i.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return pair_i[a] != pair_i[b] ? pair_i[a] < pair_i[b] : pair_j[a] < pair_j[b]; });
  for (size_t e : order)
    if (any_nonzero(pair, e, width)) {
      k.pair_i.push_back(pair_i[e]);
      k.pair_j.push_back(pair_j[e]);
      append(k.pair, pair, e, width);
    }
  for (int w = 0; w < 4; ++w) {
    order.resize(wall_grain[w].size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return wall_grain[w][a] < wall_grain[w][b]; });
    for (size_t e : order)
      if (any_nonzero(wall[w], e, width)) {
        k.wall_grain[w].push_back(wall_grain[w][e]);
        append(k.wall[w], wall[w], e, width);
      }
  }
  return k;
}

bool ContactHistory::empty() const {
  bool none = pair_i.empty();
  for (const auto& g : wall_grain) none = none && g.empty();
  return none;
}

}  // namespace gr
