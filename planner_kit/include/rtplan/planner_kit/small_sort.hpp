#pragma once

#include <iterator>
#include <utility>

namespace rtplan::planner_kit {

/// Sorts [first, last) ascending by insertion. For a grid query's few dozen ids, which come in
/// a few ascending runs (each cell's ids are in order), it does less work than std::sort's
/// set-up; the result is std::sort's for distinct values.
template <typename RandomIt>
void insertionSort(RandomIt first, RandomIt last) {
  if (first == last) {
    return;
  }
  for (RandomIt i = std::next(first); i != last; ++i) {
    auto value = std::move(*i);
    RandomIt j = i;
    for (; j != first && value < *std::prev(j); --j) {
      *j = std::move(*std::prev(j));
    }
    *j = std::move(value);
  }
}

}  // namespace rtplan::planner_kit
