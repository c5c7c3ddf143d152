#pragma once
// Typed, range-checked reading of YAML nodes with errors that name the place:
// "file:line:col: field: what is wrong". Shared by every YAML format vomcts
// reads (scenarios, expectations, sweep specs). Header-only on purpose: it is
// small and templates nothing heavy.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "core/geometry.hpp"

namespace vomcts {

/// Reads typed, range-checked fields from YAML and reports errors as
/// "file:line:col: field: what is wrong".
class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& what) const {
    const YAML::Mark m = at.Mark();
    std::ostringstream out;
    out << file_;
    if (m.line >= 0) out << ":" << m.line + 1 << ":" << m.column + 1;
    out << ": " << field << ": " << what;
    throw Error(out.str());
  }

  void require_map(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(n, field, "expected a mapping (key: value lines)");
  }

  /// Rejects keys not in `allowed` (catches typos).
  void check_keys(const YAML::Node& n, const std::string& field,
                  std::initializer_list<const char*> allowed) const {
    require_map(n, field);
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || key == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!ok) fail(kv.first, join(field, key), "unknown key (expected one of: " + list + ")");
    }
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  double real(const YAML::Node& n, const std::string& field, double lo, double hi) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, field, "expected a finite number, got " + describe(n));
    if (v < lo || v > hi)
      fail(n, field, detail::concat(v, " is out of range [", lo, ", ", hi, "]"));
    return v;
  }

  double real(const YAML::Node& map, const char* key, const std::string& field, double def,
              double lo, double hi) const {
    const YAML::Node n = map[key];
    return n.IsDefined() ? real(n, join(field, key), lo, hi) : def;
  }

  long integer(const YAML::Node& map, const char* key, const std::string& field, long def,
               long lo, long hi) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return def;
    long v = 0;
    if (!n.IsScalar() || !YAML::convert<long>::decode(n, v))
      fail(n, join(field, key), "expected an integer, got " + describe(n));
    if (v < lo || v > hi)
      fail(n, join(field, key), detail::concat(v, " is out of range [", lo, ", ", hi, "]"));
    return v;
  }

  bool boolean(const YAML::Node& map, const char* key, const std::string& field, bool def) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) return def;
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
      fail(n, join(field, key), "expected true or false, got " + describe(n));
    return v;
  }

  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a string, got " + describe(n));
    return n.Scalar();
  }

  std::string text(const YAML::Node& map, const char* key, const std::string& field,
                   const std::string& def) const {
    const YAML::Node n = map[key];
    return n.IsDefined() ? text(n, join(field, key)) : def;
  }

  std::string choice(const YAML::Node& map, const char* key, const std::string& field,
                     const std::string& def, std::initializer_list<const char*> choices) const {
    const std::string v = text(map, key, field, def);
    std::string list;
    for (const char* c : choices) {
      if (v == c) return v;
      list += (list.empty() ? "" : " | ") + std::string(c);
    }
    fail(map[key], join(field, key), "'" + v + "' is not one of " + list);
  }

  Vec2 vec2(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, field, "expected [x, y], got " + describe(n));
    return {real(n[0], field + "[0]", -1e6, 1e6), real(n[1], field + "[1]", -1e6, 1e6)};
  }

  const YAML::Node required(const YAML::Node& map, const char* key, const std::string& field) const {
    const YAML::Node n = map[key];
    if (!n.IsDefined()) fail(map, join(field, key), "missing (required)");
    return n;
  }

  const std::string& file() const { return file_; }

 private:
  static std::string describe(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }
  std::string file_;
};

}  // namespace vomcts
