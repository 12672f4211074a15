#include "solid_solver/fragments.hpp"

#include <algorithm>

namespace solid {

template <int D>
std::vector<int> fragment_labels(const SolidBody<D>& body) {
  const auto& pairs = body.neighbours();
  const auto* chains = body.fracture();
  std::vector<int> label(body.size(), -1);
  int next = 0;
  std::vector<std::size_t> stack;
  for (std::size_t seed = 0; seed < body.size(); ++seed) {
    if (label[seed] >= 0) continue;
    label[seed] = next;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      for (auto k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
        if (chains && chains->factors()[k] <= 0.0) continue;
        const auto j = pairs.neighbour[k];
        if (label[j] < 0) {
          label[j] = next;
          stack.push_back(j);
        }
      }
    }
    ++next;
  }
  return label;
}

template <int D>
FragmentCount count_fragments(const SolidBody<D>& body, std::size_t minimum_size) {
  const std::vector<int> label = fragment_labels(body);
  const int components = label.empty() ? 0 : *std::max_element(label.begin(), label.end()) + 1;
  std::vector<std::size_t> sizes(components, 0);
  for (int l : label) ++sizes[l];
  FragmentCount count;
  for (std::size_t size : sizes) {
    if (size >= minimum_size) ++count.fragments;
    if (size == 1) ++count.isolated;
    count.largest = std::max(count.largest, size);
  }
  return count;
}

template std::vector<int> fragment_labels<2>(const SolidBody<2>&);
template std::vector<int> fragment_labels<3>(const SolidBody<3>&);
template FragmentCount count_fragments<2>(const SolidBody<2>&, std::size_t);
template FragmentCount count_fragments<3>(const SolidBody<3>&, std::size_t);

}  // namespace solid
