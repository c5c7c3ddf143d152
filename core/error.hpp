#pragma once
// Errors and checks. User input is checked with VOMCTS_CHECK, which always runs
// (also in release builds) and throws vomcts::Error with the failing values;
// internal invariants use assert().
#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace vomcts {

/// Every error vomcts reports to a user. what() is one line, ready to print.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
/// Writes `part`; a floating-point number in its shortest round-trip form
/// ("0.2", not "0.20000000000000001"), so a message shows the value as the
/// user wrote it and still names it exactly.
template <typename Part>
void put_part(std::ostringstream& out, const Part& part) {
  if constexpr (std::is_floating_point_v<Part>) {
    char buf[64];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, part);
    out << (ec == std::errc() ? std::string_view(buf, static_cast<std::size_t>(end - buf)) : "nan");
  } else {
    out << part;
  }
}

template <typename... Parts>
std::string concat(const Parts&... parts) {
  std::ostringstream out;
  (put_part(out, parts), ...);
  return out.str();
}
}  // namespace detail

}  // namespace vomcts

/// Throws vomcts::Error("<message parts>") unless cond holds. Always on.
#define VOMCTS_CHECK(cond, ...)                                        \
  do {                                                                 \
    if (!(cond)) throw ::vomcts::Error(::vomcts::detail::concat(__VA_ARGS__)); \
  } while (false)
