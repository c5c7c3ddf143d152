#pragma once
// Errors and checks. User input is checked with VOMCTS_CHECK, which always runs
// (also in release builds) and throws vomcts::Error with the failing values;
// internal invariants use assert().
#include <charconv>
#include <cstddef>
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

/// Characters up to which a number whose shortest form has an exponent is
/// written out in decimals instead: 0.0001 and 1000000 read better than
/// 1e-04 and 1e+06, and 0.00000000015 (13) is clearer as 1.5e-10.
inline constexpr std::size_t kDecimalNumberChars = 12;

/// `v` as text, the one way vomcts writes numbers for people (messages,
/// tables, generated YAML and CSV): the shortest form that reads back as
/// exactly `v` ("0.2", not "0.20000000000000001"), in plain decimals when
/// that form has an exponent but its decimal one has at most
/// kDecimalNumberChars characters. Non-finite: "inf", "-inf", "nan".
template <typename Real>
std::string format_number(Real v) {
  static_assert(std::is_floating_point_v<Real>);
  char buf[400];  // the longest fixed form of a double is ~330 characters
  const auto shortest = std::to_chars(buf, buf + sizeof buf, v);
  if (shortest.ec != std::errc()) return "nan";
  const std::string_view general(buf, static_cast<std::size_t>(shortest.ptr - buf));
  if (general.find('e') == std::string_view::npos) return std::string(general);
  char fixed_buf[400];
  const auto fixed = std::to_chars(fixed_buf, fixed_buf + sizeof fixed_buf, v, std::chars_format::fixed);
  const auto n = static_cast<std::size_t>(fixed.ptr - fixed_buf);
  if (fixed.ec == std::errc() && n <= kDecimalNumberChars) return std::string(fixed_buf, n);
  return std::string(general);
}

/// format_number for a double (parameters, ranges, positions).
inline std::string format_real(double v) { return format_number(v); }

namespace detail {
/// Writes `part`; a floating-point number as format_number writes it.
template <typename Part>
void put_part(std::ostringstream& out, const Part& part) {
  if constexpr (std::is_floating_point_v<Part>) {
    out << format_number(part);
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
