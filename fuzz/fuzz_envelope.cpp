// SPDX-License-Identifier: MIT
// envelope.json through its reader; an accepted envelope is written and read back to the same
// bytes, looked up at awkward angles and curvatures (finite, within [0, 10] m/s) and clamps the
// mission, a stream and a path without exceeding it.
#include <cmath>

#include "crawlsim/io/command_config.hpp"
#include "crawlsim/io/envelope_config.hpp"
#include "crawlsim/io/json_reader.hpp"
#include "crawlsim/motion/velocity_limiter.hpp"
#include "fuzz_common.hpp"

namespace {

void check(const crawlsim::EnvelopeTable& t) {
  using namespace crawlsim;
  for (double a : {0.0, 1e-12, -1e-12, 2 * kPi, -2 * kPi, 1.0, 4.0, 1e6})
    for (double k : {0.0, -1e-300, 1e-9, 0.5, -3.0, 1e3, -1e6}) {
      const double v = t.speed_at(a, k);
      if (!std::isfinite(v) || v < 0.0 || v > 10.0) std::abort();
      const BodyTwist in{Vec2(std::cos(a), std::sin(a)) * 2.0, 2.0 * k};
      const BodyTwist out = clamp_twist(in, t);
      // The limit at the twist's own crab angle and curvature (a and k only up to rounding).
      if (out.v_B.norm() > t.speed_at(std::atan2(in.v_B.y(), in.v_B.x()), in.omega / in.v_B.norm())) std::abort();
      if (!std::isfinite(t.min_speed_between(a, -a, k))) std::abort();
    }
  const CommandSpec stream = parse_command_stream("t,vx,vy,omega\n0,0.6,0.3,0.1\n1,-1,0,-2\n2,0,0,0\n", "s.csv");
  const ClampedCommand c = clamp_command(stream, t, Vec2(0, 0), 0.0, 3600.0);
  for (const StreamCommandRow& r : std::get<StreamCommand>(c.spec.kind).rows)
    if (r.v_B.norm() > 0.0 && r.v_B.norm() > t.speed_at(std::atan2(r.v_B.y(), r.v_B.x()), r.omega / r.v_B.norm()) * (1 + 1e-9))
      std::abort();
  const CommandSpec path = parse_command(
      parse_json_text(R"({"type": "path", "speed": 0.5, "waypoints": [[1, 0], [1, 1]], "headings_deg": [90, 0]})", "p.json"), "p.json");
  clamp_command(path, t, Vec2(0, 0), 0.0, 3600.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return crawlsim::fuzz::run_one(data, size, [](const std::string& text) {
    using namespace crawlsim;
    const VelocityEnvelope env = parse_envelope(parse_json_text(text, "envelope.json"), "envelope.json");
    const std::string written = envelope_text(env);
    if (envelope_text(parse_envelope(parse_json_text(written, "e.json"), "e.json")) != written) std::abort();
    for (const EnvelopeTable& t : env.tables) check(t);
  });
}
