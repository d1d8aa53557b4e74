// SPDX-License-Identifier: MIT
#pragma once
// Shared by the generator's S0 (gait_s0.cpp) and S1 (gait_generator.cpp) halves: the ranking
// with tolerance of docs/model.md, "Ties", and the kernel dispatch.

#include <algorithm>
#include <cstddef>
#include <vector>

#include "crawlsim/gait/gait_generator.hpp"
#include "crawlsim/geometry/exact.hpp"

namespace crawlsim {

/// @brief One leg to rank: its KM [m], a tie rank (lower first), its id, and its foot's distance from
/// the CoM path [m] (larger first; 0 where it does not count).
template <class FT>
struct Ranked {
  FT km;
  int tie_rank;
  int id;
  double lateral = 0.0;
};

/// By rising KM; KMs within `tolerance` [m] of the lowest remaining one count as equal and go by
/// the lowest tie_rank, then the largest lateral distance (distances within `tolerance` count as
/// equal), then the lowest id. Returns the ids in order.
template <class FT>
std::vector<int> rank_with_tolerance(std::vector<Ranked<FT>> items, double tolerance) {
  std::vector<int> out;
  const FT tol(tolerance);
  while (!items.empty()) {
    FT lowest = items.front().km;
    for (const Ranked<FT>& it : items) lowest = min_of(lowest, it.km);
    std::vector<std::size_t> tied;
    for (std::size_t i = 0; i < items.size(); ++i)
      if (!(items[i].km > lowest + tol)) tied.push_back(i);
    int rank = items[tied.front()].tie_rank;
    for (std::size_t i : tied) rank = std::min(rank, items[i].tie_rank);
    double widest = 0.0;
    for (std::size_t i : tied)
      if (items[i].tie_rank == rank) widest = std::max(widest, items[i].lateral);
    std::size_t best = items.size();
    for (std::size_t i : tied)
      if (items[i].tie_rank == rank && items[i].lateral >= widest - tolerance &&
          (best == items.size() || items[i].id < items[best].id))
        best = i;
    out.push_back(items[best].id);
    items.erase(items.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return out;
}

template <class Fn>
auto GaitGenerator::with_kernel(bool exact_only, Fn fn) const {
  ++stats_.decisions;
  if (exact_only || kernel_ == KernelKind::Exact) return fn(static_cast<const exact::FT*>(nullptr));
  try {
    return fn(static_cast<const filtered::FT*>(nullptr));
  } catch (const UncertainDecision&) {
    ++stats_.fallbacks;
    return fn(static_cast<const exact::FT*>(nullptr));
  }
}

}  // namespace crawlsim
