// SPDX-License-Identifier: MIT
#include "crawlsim/motion/motion_source.hpp"

namespace crawlsim {

PrescribedMotion::PrescribedMotion(const MotionSpec& spec, const Vec2& com_B, double com_height_m)
    : profile_(make_motion(spec, com_B)), com_height_m_(com_height_m) {}

BodyState PrescribedMotion::state_at(double t) const { return body_state(*profile_, t, com_height_m_); }

}  // namespace crawlsim
