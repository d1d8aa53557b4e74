// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include "crawlsim/io/robot_config.hpp"
#include "crawlsim/theory/vmax.hpp"

using namespace crawlsim;

TEST_CASE("vmax with the paper's inputs gives eq. (5)", "[vmax]") {
  const VmaxResult r = compute_vmax(VmaxInputs{});
  CHECK(r.vmax == Approx((0.51 - 0.08) / (3 * 0.14)));
  CHECK(r.vmax == Approx(1.0238).epsilon(1e-4));
}
