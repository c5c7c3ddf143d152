#include "planners/vo/vo_sampler.hpp"

namespace vomcts {

Action sample_vo_action(const VoHeadings& vo, double goal_direction, const SamplerSettings& s,
                        Rng& rng) {
  if (!vo.any_safe()) {
    if (!vo.escape.empty())  // vo_fallback escape: one of the least-unsafe actions
      return vo.escape[static_cast<std::size_t>(rng.below(vo.escape.size()))];
    return {0.0, wrap_angle(rng.uniform(-kPi, kPi))};
  }
  const bool forward = !vo.forward.empty();
  const std::vector<AngleInterval>& set = forward ? vo.forward : vo.backward;
  const double speed = forward ? vo.forward_speed : vo.backward_speed;
  if (rng.uniform() < s.epsilon) return {speed, sample_in_set(set, rng)};
  for (int k = 0; k < s.attempts; ++k) {
    const double h = wrap_angle(goal_direction + rng.uniform(-s.half_width, s.half_width));
    if (set_contains(set, h)) return {speed, h};
  }
  const AngleInterval& i = set[static_cast<std::size_t>(rng.below(set.size()))];
  return {speed, wrap_angle(i.lo + rng.uniform() * i.length())};
}

}  // namespace vomcts
