// Copyright (c) 2026 The Ridge_valley_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Rand index of two labellings of the same items (Rand 1971): the fraction of the pairs of items
// on which they agree (both in one part, or both in different parts). 1 for the same partition up
// to the names of the parts. Independent of the package.

#ifndef RV3_SAMPLES_RAND_INDEX_H
#define RV3_SAMPLES_RAND_INDEX_H

#include <cstddef>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rv3_samples {

/// the Rand index of labellings `a` and `b` (same size, at least 2 items), from their contingency
/// table n_ij: agreements = C(n,2) + 2 sum C(n_ij,2) - sum C(a_i,2) - sum C(b_j,2)
template <typename LabelA, typename LabelB>
double rand_index(const std::vector<LabelA>& a, const std::vector<LabelB>& b)
{
  if (a.size() != b.size() || a.size() < 2) throw std::invalid_argument("rand_index(): two labellings of >= 2 items");
  std::map<std::pair<LabelA, LabelB>, double> both;
  std::map<LabelA, double> in_a;
  std::map<LabelB, double> in_b;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ++both[std::make_pair(a[i], b[i])];
    ++in_a[a[i]];
    ++in_b[b[i]];
  }
  auto pairs = [](double n) { return 0.5 * n * (n - 1.); };
  double same_both = 0., same_a = 0., same_b = 0.;
  for (const auto& c : both) same_both += pairs(c.second);
  for (const auto& c : in_a) same_a += pairs(c.second);
  for (const auto& c : in_b) same_b += pairs(c.second);
  const double total = pairs(double(a.size()));
  return (total + 2. * same_both - same_a - same_b) / total;
}

} // namespace rv3_samples

#endif // RV3_SAMPLES_RAND_INDEX_H
