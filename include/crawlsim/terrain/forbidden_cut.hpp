// SPDX-License-Identifier: MIT
#pragma once

#include <vector>

#include "crawlsim/geometry/convex_region.hpp"
#include "crawlsim/terrain/terrain.hpp"

namespace crawlsim {

/// @brief The foothold pieces minus the forbidden ground (docs/model.md, "Terrain"): every piece
/// P (convex, W) is split by each convex forbidden part Z that may meet it, Z dilated by the
/// terrain's clearance ε (each edge line moved outward by at least ε): with Z's edge half-planes
/// H1…Hk, P \ Z = ∪j P ∩ H1 ∩ … ∩ Hj−1 ∩ ¬Hj, disjoint convex pieces. Pieces below
/// `min_piece_area` [m²] are dropped (sound: the result stays an inner approximation of the
/// allowed part of the area). Exact clipping in FT, like every other foothold area, so the
/// filtered kernel certifies it or the decision falls back to the exact kernel.
template <class FT>
std::vector<BasicConvexRegion<FT>> cut_forbidden(const std::vector<BasicConvexRegion<FT>>& pieces, const Terrain& terrain,
                                                 double min_piece_area);

}  // namespace crawlsim
