#include "core/planner.hpp"

#include <cmath>

#include "core/error.hpp"

namespace vomcts {

double StatScalars::at(StatKey key) const {
  if (const double* v = find(key)) return *v;
  std::string present;
  for (const auto& [name, value] : values_) present += (present.empty() ? "" : ", ") + name;
  throw Error(detail::concat("planner statistic '", key.name, "' was not reported (present: ",
                             present.empty() ? "none" : present, ")"));
}

std::vector<std::string> StatScalars::drop_non_finite() {
  std::vector<std::string> dropped;
  for (auto it = values_.begin(); it != values_.end();) {
    if (std::isfinite(it->second)) {
      ++it;
    } else {
      dropped.push_back(it->first);
      it = values_.erase(it);
    }
  }
  return dropped;
}

}  // namespace vomcts
