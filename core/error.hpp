#pragma once
// Errors and checks. User input is checked with VOMCTS_CHECK, which always runs
// (also in release builds) and throws vomcts::Error with the failing values;
// internal invariants use assert().
#include <sstream>
#include <stdexcept>
#include <string>

namespace vomcts {

/// Every error vomcts reports to a user. what() is one line, ready to print.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << parts);
  return out.str();
}
}  // namespace detail

}  // namespace vomcts

/// Throws vomcts::Error("<message parts>") unless cond holds. Always on.
#define VOMCTS_CHECK(cond, ...)                                        \
  do {                                                                 \
    if (!(cond)) throw ::vomcts::Error(::vomcts::detail::concat(__VA_ARGS__)); \
  } while (false)
