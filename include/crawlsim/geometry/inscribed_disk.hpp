// SPDX-License-Identifier: MIT
#pragma once

#include "crawlsim/geometry/convex_region.hpp"

namespace crawlsim {

/// @brief A regular n-gon inscribed in the closed disk |P − centre| ≤ radius, with rational
/// vertices proven (exactly) to lie inside the circle: an inner approximation of the disk
/// (docs/model.md, soundness rule): its vertices are placed at (1 − 2⁻¹⁸) of the radius (settled
/// to 20 bits), and moved inward further until proven inside. Used for area D and the "landed by s_L" pieces.
/// `radius_squared` is the exact square of the radius; a negative radius gives the empty region.
template <class FT>
BasicConvexRegion<FT> inscribed_disk(const BasicPoint<FT>& centre, const FT& radius_squared, int vertex_count);

/// `region` ∩ disk, as an inner approximation: the region itself when all its vertices lie in
/// the closed disk (a convex region is then inside it), else clipped by the inscribed n-gon.
template <class FT>
BasicConvexRegion<FT> clip_to_disk(const BasicConvexRegion<FT>& region, const BasicPoint<FT>& centre,
                                   const FT& radius_squared, int vertex_count);

/// The area ratio of an inscribed regular n-gon to its circle: n sin(2π/n) / (2π).
double inscribed_polygon_area_ratio(int vertex_count);

}  // namespace crawlsim
