#include "sim/expectation.hpp"


#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "core/params.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts {

std::string Range::describe() const {
  const bool has_lo = lo > -std::numeric_limits<double>::infinity();
  const bool has_hi = hi < std::numeric_limits<double>::infinity();
  if (has_lo && has_hi) return lo == hi ? format_real(lo) : "[" + format_real(lo) + ", " + format_real(hi) + "]";
  if (has_lo) return ">= " + format_real(lo);
  if (has_hi) return "<= " + format_real(hi);
  return "any";
}

std::string Expectation::label() const {
  std::string s = file;
  if (!name.empty()) s += " [" + name + "]";
  s += " planner=" + (planner.empty() ? std::string("(scenario's)") : planner);
  s += " seed=" + std::to_string(seed);
  return s;
}

namespace {

constexpr long kMaxSeed = limits::kMaxSeed;  // as episode.seed

std::string where(const YamlReader& r, const YAML::Node& n, const std::string& field) {
  const YAML::Mark m = n.Mark();
  std::ostringstream out;
  out << r.file();
  if (m.line >= 0) out << ":" << m.line + 1 << ":" << m.column + 1;
  out << ": " << field;
  return out.str();
}

long read_integer(const YamlReader& r, const YAML::Node& n, const std::string& field, long lo,
                  long hi) {
  long v = 0;
  if (!read_decimal_integer(n, v))
    r.fail(n, field, "expected an integer (decimal digits), got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a list or mapping")));
  if (v < lo || v > hi) r.fail(n, field, detail::concat(v, " is out of range [", lo, ", ", hi, "]"));
  return v;
}

double read_bound(const YamlReader& r, const YAML::Node& n, const std::string& field,
                  bool integral) {
  return integral ? static_cast<double>(read_integer(r, n, field, -1000000000L, 1000000000L))
                  : r.real(n, field, -1e300, 1e300);
}

/// A number (exact), [lo, hi], or {at_least: a, at_most: b}.
Range read_range(const YamlReader& r, const YAML::Node& n, const std::string& field,
                 bool integral) {
  Range range;
  if (n.IsScalar()) {
    range.lo = range.hi = read_bound(r, n, field, integral);
  } else if (n.IsSequence()) {
    if (n.size() != 2) r.fail(n, field, "expected [lo, hi] (inclusive), a number, or {at_least, at_most}");
    range.lo = read_bound(r, n[0], field + "[0]", integral);
    range.hi = read_bound(r, n[1], field + "[1]", integral);
    if (range.lo > range.hi) r.fail(n, field, "the lower bound is above the upper one");
  } else if (n.IsMap()) {
    r.check_keys(n, field, {"at_least", "at_most"});
    if (n["at_least"].IsDefined()) range.lo = read_bound(r, n["at_least"], field + ".at_least", integral);
    if (n["at_most"].IsDefined()) range.hi = read_bound(r, n["at_most"], field + ".at_most", integral);
    if (!n["at_least"].IsDefined() && !n["at_most"].IsDefined())
      r.fail(n, field, "give at_least, at_most or both");
    if (range.lo > range.hi) r.fail(n, field, "at_least is above at_most");
  } else {
    r.fail(n, field, "expected a number, [lo, hi] or {at_least, at_most}");
  }
  return range;
}

std::optional<Range> optional_range(const YamlReader& r, const YAML::Node& map, const char* key,
                                    const std::string& field, bool integral) {
  const YAML::Node n = map[key];
  if (!n.IsDefined()) return std::nullopt;
  return read_range(r, n, YamlReader::join(field, key), integral);
}

std::optional<bool> optional_bool(const YamlReader& r, const YAML::Node& map, const char* key,
                                  const std::string& field) {
  if (!map[key].IsDefined()) return std::nullopt;
  return r.boolean(map, key, field, false);
}

CollisionExpectation read_collision(const YamlReader& r, const YAML::Node& n,
                                    const std::string& field) {
  r.check_keys(n, field, {"body", "id", "step", "substep", "robot_moving", "fault",
                          "missed_by_step_end"});
  CollisionExpectation c;
  if (n["body"].IsDefined())
    c.body = r.choice(n, "body", field, "", {"obstacle", "wall"}) == "obstacle" ? BodyKind::obstacle
                                                                                : BodyKind::wall;
  if (n["id"].IsDefined()) {
    if (!c.body) r.fail(n["id"], field + ".id", "give body (obstacle or wall) with id");
    c.id = static_cast<int>(read_integer(r, n["id"], field + ".id", 0, 1000000000L));
  }
  c.step = optional_range(r, n, "step", field, true);
  c.substep = optional_range(r, n, "substep", field, true);
  c.robot_moving = optional_bool(r, n, "robot_moving", field);
  if (n["fault"].IsDefined())
    c.robot_fault = r.choice(n, "fault", field, "", {"robot", "obstacle"}) == "robot";
  c.missed_by_step_end = optional_bool(r, n, "missed_by_step_end", field);
  return c;
}

bool is_hash_text(const std::string& s) {
  return s.size() == 16 &&
         std::all_of(s.begin(), s.end(), [](unsigned char ch) { return std::isxdigit(ch) != 0; });
}

std::vector<Expectation> read_case(const YamlReader& r, const YAML::Node& n,
                                   const std::string& field, std::uint64_t default_seed) {
  r.check_keys(n, field, {"name", "planner", "params", "seed", "seeds", "outcome", "collision",
                          "no_collision_while_moving", "steps", "path_length", "min_clearance",
                          "discounted_return", "contacts", "contacts_missed_by_step_end",
                          "warnings", "hash"});
  Expectation e;
  e.file = r.file();
  e.name = r.text(n, "name", field, "");
  e.planner = r.text(n, "planner", field, "");
  e.planner_at = n["planner"].IsDefined() ? where(r, n["planner"], field + ".planner")
                                          : where(r, n, field);
  if (const YAML::Node p = n["params"]; p.IsDefined()) {
    r.require_map(p, field + ".params");
    for (const auto& kv : p) {
      const std::string key = r.text(kv.first, field + ".params");
      e.params.push_back(key + "=" + r.text(kv.second, field + ".params." + key));
      e.params_at.push_back(where(r, kv.second, field + ".params." + key));
    }
    if (!n["planner"].IsDefined()) e.planner_at = where(r, p, field + ".params");
  }

  std::vector<std::uint64_t> seeds;
  if (n["seed"].IsDefined() && n["seeds"].IsDefined())
    r.fail(n["seeds"], field + ".seeds", "give seed or seeds, not both");
  if (n["seed"].IsDefined()) {
    seeds.push_back(static_cast<std::uint64_t>(read_integer(r, n["seed"], field + ".seed", 0, kMaxSeed)));
  } else if (const YAML::Node s = n["seeds"]; s.IsDefined()) {
    if (!s.IsSequence() || s.size() == 0) r.fail(s, field + ".seeds", "expected a non-empty list of seeds");
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string f = field + ".seeds[" + std::to_string(i) + "]";
      const auto seed = static_cast<std::uint64_t>(read_integer(r, s[i], f, 0, kMaxSeed));
      if (!seen.insert(seed).second) r.fail(s[i], f, "seed listed twice");
      seeds.push_back(seed);
    }
  } else {
    seeds.push_back(default_seed);
  }

  if (const YAML::Node o = n["outcome"]; o.IsDefined()) {
    const std::string f = field + ".outcome";
    auto one = [&](const YAML::Node& x, const std::string& fx) {
      const auto out = outcome_from_string(r.text(x, fx));
      if (!out)
        r.fail(x, fx, "'" + x.Scalar() +
                          "' is not one of success | collision | timeout | out_of_bounds | invalid_action");
      e.outcomes.push_back(*out);
    };
    if (o.IsSequence()) {
      if (o.size() == 0) r.fail(o, f, "expected an outcome or a non-empty list of outcomes");
      for (std::size_t i = 0; i < o.size(); ++i) one(o[i], f + "[" + std::to_string(i) + "]");
    } else {
      one(o, f);
    }
  }
  if (const YAML::Node c = n["collision"]; c.IsDefined()) {
    e.collision = read_collision(r, c, field + ".collision");
    const bool ends_in_contact =
        e.outcomes.empty() ||
        std::any_of(e.outcomes.begin(), e.outcomes.end(), [](Outcome o) {
          return o == Outcome::collision || o == Outcome::out_of_bounds;
        });
    if (!ends_in_contact)
      r.fail(c, field + ".collision",
             "describes the contact that ends the episode, but outcome allows neither collision "
             "nor out_of_bounds");
  }
  e.no_collision_while_moving = r.boolean(n, "no_collision_while_moving", field, false);
  e.steps = optional_range(r, n, "steps", field, true);
  e.path_length = optional_range(r, n, "path_length", field, false);
  e.min_clearance = optional_range(r, n, "min_clearance", field, false);
  e.discounted_return = optional_range(r, n, "discounted_return", field, false);
  e.contacts = optional_range(r, n, "contacts", field, true);
  e.contacts_missed_by_step_end = optional_range(r, n, "contacts_missed_by_step_end", field, true);
  e.warnings = optional_range(r, n, "warnings", field, true);

  if (const YAML::Node h = n["hash"]; h.IsDefined()) {
    const std::string f = field + ".hash";
    if (seeds.size() != 1) r.fail(h, f, "a hash pins one episode: give a single seed");
    e.hash_text = r.text(h, f);
    std::string lower = e.hash_text;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    if (lower != "new" && !is_hash_text(lower))
      r.fail(h, f, "expected 16 hex digits (or new, to be pinned by vomcts test --update), got '" +
                       e.hash_text + "'");
    if (lower != "new") e.hash = std::stoull(lower, nullptr, 16);
    e.hash_pinned = true;
    e.hash_mark = {h.Mark().line, h.Mark().column};
  }

  std::vector<Expectation> out;
  for (std::uint64_t seed : seeds) {
    out.push_back(e);
    out.back().seed = seed;
  }
  return out;
}

std::string describe_contact(const ContactEvent& c) {
  return detail::concat(c.kind == BodyKind::obstacle ? "obstacle " : "wall ", c.body_id,
                        " at step ", c.step, " substep ", c.substep);
}

std::string describe_body(std::optional<BodyKind> kind, std::optional<int> id) {
  std::string s = !kind ? "any body" : *kind == BodyKind::obstacle ? "obstacle" : "wall";
  if (id) s += " " + std::to_string(*id);
  return s;
}

/// Three significant digits, for values shown for context only.
std::string short_real(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

const char* yes_no(bool b) { return b ? "true" : "false"; }

}  // namespace

std::vector<Expectation> read_expectations(const YamlReader& r, const YAML::Node& expect,
                                           std::uint64_t default_seed) {
  std::vector<Expectation> out;
  if (expect.IsMap()) return read_case(r, expect, "expect", default_seed);
  if (!expect.IsSequence() || expect.size() == 0)
    r.fail(expect, "expect", "expected a mapping (one case) or a non-empty list of cases");
  std::set<std::string> names;
  for (std::size_t i = 0; i < expect.size(); ++i) {
    const std::string f = "expect[" + std::to_string(i) + "]";
    auto cases = read_case(r, expect[i], f, default_seed);
    const std::string& name = cases.front().name;
    if (name.empty()) r.fail(expect[i], f + ".name", "missing: a list of cases needs a name for each");
    if (!names.insert(name).second) r.fail(expect[i]["name"], f + ".name", "'" + name + "' used twice");
    out.insert(out.end(), cases.begin(), cases.end());
  }
  return out;
}

RegressionFile load_regression_file(const std::string& path) {
  RegressionFile f;
  f.text = read_text_file(path, limits::kScenarioFileBytes);
  const std::string base = std::filesystem::path(path).parent_path().string();
  f.scenario = parse_scenario(f.text, path, base.empty() ? "." : base);
  // parse_scenario accepted the text: it is a YAML mapping with a valid block.
  const YAML::Node root = load_yaml(f.text, path);
  if (const YAML::Node x = root["expect"]; x.IsDefined())
    f.cases = read_expectations(YamlReader(path), x, f.scenario.episode.seed);
  return f;
}

CheckResult check_expectation(const Expectation& e, const EpisodeRecord& record) {
  CheckResult res;
  const EpisodeSummary& s = record.summary;
  auto fail = [&res](const std::string& what) { res.failures.push_back(what); };
  auto range = [&](const char* field, const std::optional<Range>& r, double actual) {
    if (r && !r->contains(actual))
      fail(detail::concat(field, ": expected ", r->describe(), ", got ", format_real(actual)));
  };

  if (!e.outcomes.empty() &&
      std::find(e.outcomes.begin(), e.outcomes.end(), s.outcome) == e.outcomes.end()) {
    std::string want;
    for (Outcome o : e.outcomes) want += (want.empty() ? "" : " or ") + std::string(to_string(o));
    std::string got = to_string(s.outcome);
    if (s.collision) got += " (" + describe_contact(*s.collision) + ")";
    else got += detail::concat(" after ", s.steps, " steps");
    fail("outcome: expected " + want + ", got " + got);
  }
  if (e.collision) {
    const CollisionExpectation& c = *e.collision;
    if (!s.collision) {
      fail(detail::concat("collision: expected ", describe_body(c.body, c.id),
                          c.step ? " at step " + c.step->describe() : std::string(),
                          ", got none (", to_string(s.outcome), " after ", s.steps, " steps)"));
    } else {
      const ContactEvent& a = *s.collision;
      if ((c.body && *c.body != a.kind) || (c.id && *c.id != a.body_id))
        fail("collision.body: expected " + describe_body(c.body, c.id) + ", got " +
             describe_body(a.kind, a.body_id));
      range("collision.step", c.step, a.step);
      range("collision.substep", c.substep, a.substep);
      if (c.robot_moving && *c.robot_moving != a.robot_moving)
        fail(detail::concat("collision.robot_moving: expected ", yes_no(*c.robot_moving), ", got ",
                            yes_no(a.robot_moving)));
      const bool robot_fault = robot_at_fault(a);
      if (c.robot_fault && *c.robot_fault != robot_fault)
        fail(detail::concat("collision.fault: expected ", *c.robot_fault ? "robot" : "obstacle",
                            ", got ", robot_fault ? "robot" : "obstacle", " (robot_share ",
                            short_real(a.robot_share), ", obstacle_share ",
                            short_real(a.obstacle_share), ")"));
      if (c.missed_by_step_end && *c.missed_by_step_end != a.missed_by_step_end)
        fail(detail::concat("collision.missed_by_step_end: expected ", yes_no(*c.missed_by_step_end),
                            ", got ", yes_no(a.missed_by_step_end)));
    }
  }
  if (e.no_collision_while_moving) {
    // Every contact that is a collision (not a border: that is out_of_bounds),
    // ended the episode or not (step_end mode lets contacts pass).
    std::optional<ContactEvent> first;
    for (const StepRecord& st : record.steps)
      for (const ContactEvent& c : st.contacts)
        if (!first && c.robot_moving && !c.border_wall) first = c;
    if (!first && s.collided_while_moving) first = s.collision;
    if (first) fail("no_collision_while_moving: " + describe_contact(*first) + " while moving");
  }
  range("steps", e.steps, s.steps);
  range("path_length", e.path_length, s.path_length);
  range("min_clearance", e.min_clearance, s.min_clearance);
  range("discounted_return", e.discounted_return, s.discounted_return);
  range("contacts", e.contacts, s.contacts);
  range("contacts_missed_by_step_end", e.contacts_missed_by_step_end, s.contacts_missed_by_step_end);
  range("warnings", e.warnings, s.warnings);
  if (e.hash_pinned && (!e.hash || *e.hash != s.hash)) {
    res.hash_differs = true;
    fail(e.hash ? "hash: expected " + hash_hex(*e.hash) + ", got " + hash_hex(s.hash)
                : "hash: not pinned yet ('" + e.hash_text + "'), got " + hash_hex(s.hash));
  }
  return res;
}

std::string apply_scalar_edits(const std::string& text, std::vector<ScalarEdit> edits,
                               const std::string& name_for_errors) {
  // yaml-cpp's marks skip a leading UTF-8 byte order mark: line 1 starts after it.
  const bool bom = text.compare(0, 3, "\xEF\xBB\xBF") == 0;
  std::vector<std::size_t> line_start = {bom ? std::size_t{3} : std::size_t{0}};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_start.push_back(i + 1);
  struct Located {
    std::size_t at;
    const ScalarEdit* edit;
  };
  std::vector<Located> located;
  for (const ScalarEdit& e : edits) {
    auto fail = [&](const char* what) {
      throw Error(detail::concat(name_for_errors, ":", e.mark.line + 1, ":", e.mark.column + 1,
                                 ": cannot update '", e.old_text, "': ", what));
    };
    if (e.mark.line < 0 || static_cast<std::size_t>(e.mark.line) >= line_start.size())
      fail("no such line");
    std::size_t at = line_start[static_cast<std::size_t>(e.mark.line)] +
                     static_cast<std::size_t>(e.mark.column);
    if (at < text.size() && (text[at] == '"' || text[at] == '\'')) ++at;
    if (at > text.size() || text.compare(at, e.old_text.size(), e.old_text) != 0)
      fail("the text there differs (was the file edited meanwhile?)");
    located.push_back({at, &e});
  }
  std::sort(located.begin(), located.end(),
            [](const Located& a, const Located& b) { return a.at > b.at; });
  for (std::size_t i = 1; i < located.size(); ++i)
    VOMCTS_CHECK(located[i].at + located[i].edit->old_text.size() <= located[i - 1].at,
                 name_for_errors, ":", located[i].edit->mark.line + 1,
                 ": two edits of the same text");
  std::string out = text;
  for (const Located& l : located) out.replace(l.at, l.edit->old_text.size(), l.edit->new_text);
  return out;
}

}  // namespace vomcts
