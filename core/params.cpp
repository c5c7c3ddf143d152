#include "core/params.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/error.hpp"

namespace vomcts {

namespace {

/// A default's value text: the shortest form that reads back as `v`, with an
/// exponent where that is shorter ("1e-09"). Value texts are identities, not
/// text for people: they enter sweep configs (resume) and record headers, so
/// they must not follow format_number's display choices.
std::string value_text(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

}  // namespace

ParamSpec ParamSpec::real(std::string name, double def, double lo, double hi, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::real;
  s.default_value = value_text(def);
  s.min = lo;
  s.max = hi;
  s.doc = std::move(doc);
  return s;
}

ParamSpec ParamSpec::integer(std::string name, long def, long lo, long hi, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::integer;
  s.default_value = std::to_string(def);
  s.min = static_cast<double>(lo);
  s.max = static_cast<double>(hi);
  s.doc = std::move(doc);
  return s;
}

ParamSpec ParamSpec::boolean(std::string name, bool def, std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::boolean;
  s.default_value = def ? "true" : "false";
  s.doc = std::move(doc);
  return s;
}

ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string doc) {
  ParamSpec s;
  s.name = std::move(name);
  s.type = ParamType::choice;
  s.default_value = std::move(def);
  s.choices = std::move(choices);
  s.doc = std::move(doc);
  return s;
}

std::optional<double> parse_real(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long> parse_integer(const std::string& text) {
  long v = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

std::optional<bool> parse_bool(const std::string& text) {
  if (text == "true" || text == "1" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "0" || text == "no" || text == "off") return false;
  return std::nullopt;
}

Params::Params(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {
  for (const ParamSpec& s : specs_) {
    VOMCTS_CHECK(!values_.count(s.name), "parameter '", s.name, "' declared twice");
    values_[s.name] = s.default_value;
    set(s.name, s.default_value);  // validates the declaration itself
  }
}

const ParamSpec& Params::spec(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return s;
  std::string known;
  for (const ParamSpec& s : specs_) known += (known.empty() ? "" : ", ") + s.name;
  throw Error(detail::concat("unknown parameter '", name, "' (known: ", known, ")"));
}

bool Params::has(const std::string& name) const { return values_.count(name) != 0; }

void Params::set(const std::string& name, const std::string& value) {
  const ParamSpec& s = spec(name);
  switch (s.type) {
    case ParamType::real: {
      const auto v = parse_real(value);
      VOMCTS_CHECK(v, "parameter '", name, "': '", value, "' is not a finite number");
      VOMCTS_CHECK(*v >= s.min && *v <= s.max, "parameter '", name, "': ", *v,
                   " is outside [", s.min, ", ", s.max, "]");
      break;
    }
    case ParamType::integer: {
      const auto v = parse_integer(value);
      VOMCTS_CHECK(v, "parameter '", name, "': '", value, "' is not an integer");
      VOMCTS_CHECK(*v >= s.min && *v <= s.max, "parameter '", name, "': ", *v,
                   " is outside [", static_cast<long>(s.min), ", ", static_cast<long>(s.max),
                   "]");
      break;
    }
    case ParamType::boolean:
      VOMCTS_CHECK(parse_bool(value), "parameter '", name, "': '", value,
                   "' is not true or false");
      break;
    case ParamType::choice: {
      bool ok = false;
      std::string list;
      for (const auto& c : s.choices) {
        ok = ok || c == value;
        list += (list.empty() ? "" : " | ") + c;
      }
      VOMCTS_CHECK(ok, "parameter '", name, "': '", value, "' is not one of ", list);
      break;
    }
  }
  values_[name] = value;
}

void Params::set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  VOMCTS_CHECK(eq != std::string::npos && eq > 0, "'", assignment,
               "' is not of the form name=value");
  set(assignment.substr(0, eq), assignment.substr(eq + 1));
}

double Params::real(const std::string& name) const {
  const ParamSpec& s = spec(name);
  VOMCTS_CHECK(s.type == ParamType::real || s.type == ParamType::integer, "parameter '", name,
               "' is not numeric");
  return *parse_real(values_.at(name));
}

long Params::integer(const std::string& name) const {
  VOMCTS_CHECK(spec(name).type == ParamType::integer, "parameter '", name, "' is not an integer");
  return *parse_integer(values_.at(name));
}

bool Params::boolean(const std::string& name) const {
  VOMCTS_CHECK(spec(name).type == ParamType::boolean, "parameter '", name, "' is not boolean");
  return *parse_bool(values_.at(name));
}

const std::string& Params::text(const std::string& name) const {
  spec(name);
  return values_.at(name);
}

bool is_plain_name(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) != 0 || c == '_' || c == '.' || c == '+' || c == '-';
  });
}

}  // namespace vomcts
