#pragma once
// Named parameters, declared once with type, default, range and a one-line doc
// (in the spirit of OMPL's ParamSet), and set by name from the CLI or a
// scenario file. Values are validated when set.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"  // format_real

namespace vomcts {

enum class ParamType { real, integer, boolean, choice };

/// Declaration of one parameter.
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string default_value;          ///< as text, e.g. "10", "true", "endpoint"
  double min = -1e300;                ///< inclusive, for real and integer
  double max = 1e300;                 ///< inclusive, for real and integer
  std::vector<std::string> choices;   ///< for choice
  std::string doc;                    ///< one line, with units

  static ParamSpec real(std::string name, double def, double lo, double hi, std::string doc);
  static ParamSpec integer(std::string name, long def, long lo, long hi, std::string doc);
  static ParamSpec boolean(std::string name, bool def, std::string doc);
  static ParamSpec choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string doc);
};

/// A set of parameter values for one declaration list. Unknown names and
/// invalid values throw vomcts::Error naming the parameter and the value.
class Params {
 public:
  Params() = default;
  explicit Params(std::vector<ParamSpec> specs);

  /// Sets `name` from text; throws on an unknown name or a bad value.
  void set(const std::string& name, const std::string& value);
  /// "name=value"
  void set_assignment(const std::string& assignment);
  bool has(const std::string& name) const;

  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;

  const std::vector<ParamSpec>& specs() const { return specs_; }
  /// name -> value text, every declared parameter, in declaration order of names.
  const std::map<std::string, std::string>& values() const { return values_; }

 private:
  const ParamSpec& spec(const std::string& name) const;
  std::vector<ParamSpec> specs_;
  std::map<std::string, std::string> values_;
};

/// Parses text as a finite double / integer / bool; nullopt when it is not one.
std::optional<double> parse_real(const std::string& text);
std::optional<long> parse_integer(const std::string& text);
std::optional<bool> parse_bool(const std::string& text);
/// A name that can name files and keys: non-empty, letters, digits and _ . + - only
/// (planner names, sweep labels and scenario names).
bool is_plain_name(const std::string& s);

}  // namespace vomcts
