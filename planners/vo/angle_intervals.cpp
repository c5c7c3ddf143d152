#include "planners/vo/angle_intervals.hpp"

#include <algorithm>
#include <cmath>

namespace vomcts {

namespace {
/// Angle wrapped to [-pi, pi), the convention of AngleInterval::lo.
double wrap_lo(double a) {
  const double w = wrap_angle(a);
  return w >= kPi ? -kPi : w;
}
}  // namespace

void SafeSetBuilder::reset(const HeadingWindow& window) {
  full_ = window.full_circle();
  width_ = full_ ? kTwoPi : 2.0 * std::max(window.half_width, 0.0);
  start_ = full_ ? window.center - kPi : window.center - window.half_width;
  all_forbidden_ = false;
  cuts_.clear();
}

void SafeSetBuilder::add_cut(double x0, double x1) {
  // A window of zero width is the single heading x = 0: either inside the
  // open cut or not; there is nothing to cut.
  if (width_ == 0.0) {
    if (x0 < 0.0 && x1 > 0.0) all_forbidden_ = true;
    return;
  }
  const double lo = std::max(x0, 0.0);
  const double hi = std::min(x1, width_);
  if (lo < hi) cuts_.emplace_back(lo, hi);
}

void SafeSetBuilder::forbid(double center, double half_width) {
  if (!(half_width > 0.0) || all_forbidden_) return;
  if (half_width >= kPi) {
    all_forbidden_ = true;
    return;
  }
  // In window coordinates the arc starts at x0 in [0, 2 pi) and may run past
  // 2 pi, where it continues from x = 0 (the same heading as x = 2 pi).
  const double x0 = wrap_positive(center - half_width - start_);
  const double x1 = x0 + 2.0 * half_width;
  add_cut(x0, x1);
  if (x1 > kTwoPi) add_cut(x0 - kTwoPi, x1 - kTwoPi);
}

void SafeSetBuilder::finish(std::vector<AngleInterval>& out) {
  out.clear();
  if (all_forbidden_) return;
  std::sort(cuts_.begin(), cuts_.end());
  // The safe set is the window minus the union of the open cuts: sweep the
  // cuts in order and keep the gaps. Touching cuts leave a single heading,
  // which the minimum width drops.
  bool starts_at_zero = false;
  bool ends_at_width = false;
  double cur = 0.0;
  const double min_width = std::min(kMinSafeWidth, width_);  // a zero-width window keeps its heading
  auto emit = [&](double a, double b) {
    if (b - a < min_width) return;
    if (a == 0.0) starts_at_zero = true;
    if (b == width_) ends_at_width = true;
    out.push_back({a, b});  // window coordinates for now
  };
  for (const auto& [a, b] : cuts_) {
    if (a > cur) emit(cur, a);
    cur = std::max(cur, b);
  }
  if (cur < width_ || width_ == 0.0) emit(cur, width_);

  if (full_ && out.size() == 1 && starts_at_zero && ends_at_width) {
    out.front() = {-kPi, kPi};  // nothing forbidden on the full circle
    return;
  }
  if (full_ && out.size() >= 2 && starts_at_zero && ends_at_width) {
    // On the full circle x = 0 and x = 2 pi are one heading: the first and
    // last gaps are one interval running through it.
    out.back().hi += out.front().hi - out.front().lo;
    out.erase(out.begin());
  }
  for (AngleInterval& i : out) {
    const double length = i.hi - i.lo;
    i.lo = wrap_lo(start_ + i.lo);
    i.hi = i.lo + length;
  }
  std::sort(out.begin(), out.end(),
            [](const AngleInterval& a, const AngleInterval& b) { return a.lo < b.lo; });
}

bool interval_contains(const AngleInterval& interval, double heading, double tolerance) {
  const double d = wrap_positive(heading - interval.lo);
  return d <= interval.length() + tolerance || d >= kTwoPi - tolerance;
}

bool set_contains(const std::vector<AngleInterval>& set, double heading, double tolerance) {
  for (const AngleInterval& i : set)
    if (interval_contains(i, heading, tolerance)) return true;
  return false;
}

double set_length(const std::vector<AngleInterval>& set) {
  double total = 0.0;
  for (const AngleInterval& i : set) total += i.length();
  return total;
}

double heading_at(const std::vector<AngleInterval>& set, double offset) {
  double u = offset;
  for (const AngleInterval& i : set) {
    if (u < i.length()) return wrap_angle(i.lo + u);
    u -= i.length();
  }
  return wrap_angle(set.back().hi);  // offset reached the total (or rounding did)
}

void spread_headings(const std::vector<AngleInterval>& set, int count, std::vector<double>& out) {
  const double total = set_length(set);
  if (count <= 0) return;
  if (!(total > 0.0)) {  // single headings (a zero-width turning window)
    for (std::size_t k = 0; k < set.size() && static_cast<int>(k) < count; ++k)
      out.push_back(wrap_angle(set[k].lo));
    return;
  }
  double cumulative = 0.0;
  long given = 0;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const AngleInterval& i = set[k];
    cumulative += i.length();
    // Cumulative rounding: the shares telescope to exactly `count`.
    const long upto = k + 1 == set.size()
                          ? count
                          : static_cast<long>(std::floor(count * cumulative / total + 0.5));
    const long n = upto - given;
    given = upto;
    for (long j = 0; j < n; ++j)
      out.push_back(wrap_angle(i.lo + (static_cast<double>(j) + 0.5) * i.length() / n));
  }
}

}  // namespace vomcts
