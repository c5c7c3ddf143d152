#include "planners/vo/vo_sampler.hpp"

namespace vomcts {

Action sample_vo_action(const VoHeadings& vo, double goal_direction, const SamplerSettings& s,
                        Rng& rng) {
  if (!vo.any_safe()) return {0.0, wrap_angle(rng.uniform(-kPi, kPi))};
  if (rng.uniform() < s.epsilon) {
    const double forward = set_length(vo.forward);
    const double u = rng.uniform() * (forward + set_length(vo.backward));
    if (u < forward || vo.backward.empty()) return {vo.forward_speed, heading_at(vo.forward, u)};
    return {vo.backward_speed, heading_at(vo.backward, u - forward)};
  }
  for (int k = 0; k < s.attempts; ++k) {
    const double h = wrap_angle(goal_direction + rng.uniform(-s.half_width, s.half_width));
    if (set_contains(vo.forward, h)) return {vo.forward_speed, h};
    if (set_contains(vo.backward, h)) return {vo.backward_speed, h};
  }
  const std::size_t n = vo.forward.size() + vo.backward.size();
  const std::size_t k = static_cast<std::size_t>(rng.below(n));
  const bool forward = k < vo.forward.size();
  const AngleInterval& i = forward ? vo.forward[k] : vo.backward[k - vo.forward.size()];
  return {forward ? vo.forward_speed : vo.backward_speed,
          wrap_angle(i.lo + rng.uniform() * i.length())};
}

}  // namespace vomcts
