#include "sim/crowd/recorded.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/limits.hpp"
#include "sim/atomic_file.hpp"

namespace vomcts {

namespace {

/// Times within this of each other are the same annotation time (s).
constexpr double kTimeEpsilon = 1e-9;

struct Row {
  double frame;
  int id;
  Vec2 position;
};

/// Every annotation row, in file order, with per-id checks.
class TrackBuilder {
 public:
  TrackBuilder(std::string name, double spf, const SceneTransform& t)
      : name_(std::move(name)), spf_(spf), transform_(t) {}

  void add(long line, double frame, double id, const Vec2& p) {
    VOMCTS_CHECK(frame >= 0.0 && frame <= 1e9 && frame == std::floor(frame), name_, ":", line,
                 ": frame ", frame, " is not a whole number in [0, 1e9]");
    VOMCTS_CHECK(id >= 0.0 && id <= 1e9 && id == std::floor(id), name_, ":", line, ": pedestrian id ",
                 id, " is not a whole number in [0, 1e9]");
    VOMCTS_CHECK(std::abs(p.x()) <= limits::kSceneCoordinate && std::abs(p.y()) <= limits::kSceneCoordinate,
                 name_, ":", line, ": position (", p.x(), ", ", p.y(), ") is beyond ", limits::kSceneCoordinate, " m");
    const int pid = static_cast<int>(id);
    auto [it, fresh] = index_.try_emplace(pid, tracks_.size());
    if (fresh) {
      // Checked as each new id appears: a file of one-row ids must fail
      // here, at the first id past the limit, not after holding them all.
      if (tracks_.size() >= static_cast<std::size_t>(limits::kObstacles)) {
        index_.erase(it);
        throw Error(detail::concat(name_, ":", line, ": more than ", limits::kObstacles,
                                   " pedestrians (the obstacle limit of a scenario)"));
      }
      tracks_.push_back({});
      tracks_.back().source_id = pid;
      last_frame_.push_back(-1.0);
    }
    const std::size_t k = it->second;
    VOMCTS_CHECK(frame != last_frame_[k], name_, ":", line, ": pedestrian ", pid,
                 " is listed twice at frame ", frame);
    VOMCTS_CHECK(frame > last_frame_[k], name_, ":", line, ": frame ", frame, " of pedestrian ", pid,
                 " goes backwards (after frame ", last_frame_[k], ")");
    last_frame_[k] = frame;
    tracks_[k].times.push_back(frame * spf_);
    tracks_[k].positions.push_back(transform_.apply(p));
    frames_.push_back(frame);
  }

  RecordedScene finish() {
    VOMCTS_CHECK(!tracks_.empty(), name_, ": no annotation rows");
    RecordedScene s;
    s.path = name_;
    std::sort(frames_.begin(), frames_.end());
    frames_.erase(std::unique(frames_.begin(), frames_.end()), frames_.end());
    s.frames = static_cast<int>(frames_.size());
    std::map<double, int> steps;
    for (std::size_t i = 1; i < frames_.size(); ++i) ++steps[frames_[i] - frames_[i - 1]];
    double mode = 1.0;
    int best = 0;
    for (const auto& [d, n] : steps)
      if (n > best) best = n, mode = d;
    s.annotation_step = mode * spf_;
    s.first_time = frames_.front() * spf_;
    s.last_time = frames_.back() * spf_;
    // Tracks ordered by id, so ids map to obstacles the same way whatever the row order.
    std::sort(tracks_.begin(), tracks_.end(),
              [](const RecordedTrack& a, const RecordedTrack& b) { return a.source_id < b.source_id; });
    s.tracks = std::make_shared<const std::vector<RecordedTrack>>(std::move(tracks_));
    return s;
  }

 private:
  std::string name_;
  double spf_;
  SceneTransform transform_;
  std::map<int, std::size_t> index_;
  std::vector<RecordedTrack> tracks_;
  std::vector<double> last_frame_;
  std::vector<double> frames_;
};

/// Splits `text` into lines without copying; calls f(line_number, line).
template <typename F>
void for_each_line(std::string_view text, F f) {
  long line_no = 0;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    f(line_no, line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
}

/// The whitespace-separated numbers of a line, at most `cap` (one more tells "too many").
int read_numbers(std::string_view line, double* out, int cap, bool& bad) {
  int n = 0;
  std::size_t i = 0;
  bad = false;
  std::string token;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (n == cap) return n + 1;
    token.assign(line.substr(i, j - i));
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size()) bad = true;
    out[n++] = v;
    i = j;
  }
  return n;
}

void parse_obsmat_line(TrackBuilder& b, const std::string& name, long line_no, std::string_view line) {
  if (line.find_first_not_of(" \t") == std::string_view::npos || line.front() == '#') return;
  double v[8];
  bool bad = false;
  const int n = read_numbers(line, v, 8, bad);
  VOMCTS_CHECK(n == 8, name, ":", line_no, ": expected 8 numbers (frame ped_id pos_x pos_z pos_y v_x v_z v_y), got ",
               n > 8 ? std::string("more") : std::to_string(n));
  VOMCTS_CHECK(!bad, name, ":", line_no, ": a field is not a number");
  for (int k = 0; k < 8; ++k)
    VOMCTS_CHECK(std::isfinite(v[k]), name, ":", line_no, ": field ", k + 1, " is not finite (", v[k], ")");
  b.add(line_no, v[0], v[1], Vec2(v[2], v[4]));
}

void parse_trajnet_line(TrackBuilder& b, const std::string& name, long line_no, std::string_view line) {
  if (line.find_first_not_of(" \t") == std::string_view::npos) return;
  nlohmann::json j = nlohmann::json::parse(line.begin(), line.end(), nullptr, false);
  VOMCTS_CHECK(!j.is_discarded() && j.is_object(), name, ":", line_no, ": not a JSON object");
  if (j.contains("scene")) return;  // scene records group tracks; replay needs the tracks only
  VOMCTS_CHECK(j.contains("track") && j["track"].is_object(), name, ":", line_no,
               ": expected a {\"scene\": ...} or {\"track\": ...} record");
  const nlohmann::json& tr = j["track"];
  auto number = [&](const char* key) {
    VOMCTS_CHECK(tr.contains(key) && tr[key].is_number(), name, ":", line_no, ": track.", key,
                 " is missing or not a number");
    const double v = tr[key].get<double>();
    VOMCTS_CHECK(std::isfinite(v), name, ":", line_no, ": track.", key, " is not finite");
    return v;
  };
  b.add(line_no, number("f"), number("p"), Vec2(number("x"), number("y")));
}

/// The per-line parser of `format`.
auto line_parser(RecordedFormat format) {
  return format == RecordedFormat::obsmat ? &parse_obsmat_line : &parse_trajnet_line;
}

void check_seconds_per_frame(double spf, const std::string& name) {
  VOMCTS_CHECK(std::isfinite(spf) && spf > 0.0, name, ": seconds_per_frame must be > 0, got ", spf);
}

/// Removes a trailing carriage return (files written on Windows).
std::string_view without_cr(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

/// The lines of a file read in chunks (never held whole): f(line_number, line),
/// as for_each_line would give them.
template <typename F>
void for_each_file_line(const std::string& path, std::size_t max_bytes, F f) {
  long line_no = 0;
  std::string partial;  // bytes after the last newline seen
  read_file_chunks(path, max_bytes, [&](std::string_view chunk) {
    while (!chunk.empty()) {
      const std::size_t nl = chunk.find('\n');
      if (nl == std::string_view::npos) {
        partial.append(chunk);
        VOMCTS_CHECK(partial.size() <= limits::kRecordingLineBytes, path, ":", line_no + 1,
                     ": a line longer than ", limits::kRecordingLineBytes, " bytes");
        return;
      }
      std::string_view line = chunk.substr(0, nl);
      if (!partial.empty()) {
        partial.append(line);
        line = partial;
      }
      f(++line_no, without_cr(line));
      partial.clear();
      chunk.remove_prefix(nl + 1);
    }
  });
  if (!partial.empty()) f(++line_no, without_cr(partial));
}

}  // namespace

Vec2 SceneTransform::apply(const Vec2& p) const {
  const Vec2 f(flip_x ? -p.x() : p.x(), flip_y ? -p.y() : p.y());
  const double c = std::cos(rotate), s = std::sin(rotate);
  return Vec2(c * f.x() - s * f.y(), s * f.x() + c * f.y()) + translate;
}

RecordedScene parse_recorded(const std::string& text, const std::string& name, RecordedFormat format,
                             double spf, const SceneTransform& t) {
  check_seconds_per_frame(spf, name);
  TrackBuilder b(name, spf, t);
  const auto parse_line = line_parser(format);
  for_each_line(text, [&](long line_no, std::string_view line) { parse_line(b, name, line_no, line); });
  return b.finish();
}

RecordedScene load_recorded(const std::string& path, RecordedFormat format, double spf,
                            const SceneTransform& t) {
  check_seconds_per_frame(spf, path);
  TrackBuilder b(path, spf, t);
  const auto parse_line = line_parser(format);
  for_each_file_line(path, limits::kRecordingFileBytes,
                     [&](long line_no, std::string_view line) { parse_line(b, path, line_no, line); });
  return b.finish();
}

namespace {

/// `text` with every XML comment (`<!-- ... -->`, across lines too) blanked
/// to spaces, newlines kept: a `<Line>` commented out is no wall, and line
/// numbers stay those of the file.
std::string without_xml_comments(std::string text, const std::string& name) {
  for (std::size_t at = text.find("<!--"); at != std::string::npos; at = text.find("<!--", at)) {
    const std::size_t end = text.find("-->", at + 4);
    VOMCTS_CHECK(end != std::string::npos, name, ":",
                 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'),
                 ": comment <!-- not closed by -->");
    for (std::size_t i = at; i < end + 3; ++i)
      if (text[i] != '\n') text[i] = ' ';
    at = end + 3;
  }
  return text;
}

}  // namespace

std::vector<Segment> parse_map_xml(const std::string& raw, const std::string& name,
                                   const SceneTransform& t) {
  const std::string text = without_xml_comments(raw, name);
  std::vector<Segment> out;
  std::size_t lines = 0;
  for_each_line(text, [&](long line_no, std::string_view line) {
    for (std::size_t at = line.find("<Line"); at != std::string_view::npos; at = line.find("<Line", at + 5)) {
      if (at + 5 < line.size() && line[at + 5] != ' ' && line[at + 5] != '\t') continue;  // <Lines>
      const std::size_t close = line.find('>', at);
      VOMCTS_CHECK(close != std::string_view::npos, name, ":", line_no, ": <Line> tag not closed on its line");
      // Counted before it is kept: 10^6 lines fail here, not in the world.
      VOMCTS_CHECK(++lines <= limits::kMapXmlWalls, name, ":", line_no, ": more than ", limits::kMapXmlWalls,
                   " <Line> walls");
      const std::string_view tag = line.substr(at, close - at);
      auto attribute = [&](const char* key) {
        const std::string needle = std::string(" ") + key + "=\"";
        const std::size_t k = tag.find(needle);
        VOMCTS_CHECK(k != std::string_view::npos, name, ":", line_no, ": <Line> without ", key);
        VOMCTS_CHECK(tag.find(needle, k + 1) == std::string_view::npos, name, ":", line_no, ": <Line> gives ",
                     key, " twice");
        const std::size_t begin = k + needle.size();
        const std::size_t end = tag.find('"', begin);
        VOMCTS_CHECK(end != std::string_view::npos, name, ":", line_no, ": ", key, " is not quoted");
        const std::string value(tag.substr(begin, end - begin));
        char* stop = nullptr;
        const double v = std::strtod(value.c_str(), &stop);
        VOMCTS_CHECK(!value.empty() && stop == value.c_str() + value.size() && std::isfinite(v), name,
                     ":", line_no, ": ", key, "=\"", value.substr(0, 64), "\" is not a finite number");
        VOMCTS_CHECK(std::abs(v) <= limits::kSceneCoordinate, name, ":", line_no, ": ", key, "=\"", value,
                     "\" is beyond ", limits::kSceneCoordinate, " m");
        return v;
      };
      const Segment s{t.apply(Vec2(attribute("x1"), attribute("y1"))),
                      t.apply(Vec2(attribute("x2"), attribute("y2")))};
      if ((s.a - s.b).norm() > 1e-9) out.push_back(s);
    }
  });
  VOMCTS_CHECK(!out.empty(), name, ": no <Line x1= y1= x2= y2=/> segments");
  return out;
}

std::vector<Segment> load_map_xml(const std::string& path, const SceneTransform& t) {
  return parse_map_xml(read_text_file(path, limits::kMapXmlFileBytes), path, t);
}

std::optional<Vec2> sample_track(const RecordedTrack& tr, double t, double max_gap, const Bounds& crop) {
  const std::vector<double>& ts = tr.times;
  if (ts.empty() || t < ts.front() - kTimeEpsilon || t > ts.back() + kTimeEpsilon) return std::nullopt;
  // First annotation after t (or the last one).
  std::size_t hi = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin());
  Vec2 p;
  if (hi == 0) {
    p = tr.positions.front();
  } else if (hi == ts.size() || std::abs(t - ts[hi - 1]) <= kTimeEpsilon) {
    p = tr.positions[hi - 1];
  } else {
    const double gap = ts[hi] - ts[hi - 1];
    if (gap > max_gap + kTimeEpsilon) return std::nullopt;
    const double f = (t - ts[hi - 1]) / gap;
    p = tr.positions[hi - 1] + f * (tr.positions[hi] - tr.positions[hi - 1]);
  }
  if (!crop.contains(p)) return std::nullopt;
  return p;
}

double track_max_speed(const RecordedTrack& tr, double max_gap) {
  double fastest = 0.0;
  for (std::size_t i = 1; i < tr.times.size(); ++i) {
    const double gap = tr.times[i] - tr.times[i - 1];
    if (gap > max_gap + kTimeEpsilon) continue;
    fastest = std::max(fastest, (tr.positions[i] - tr.positions[i - 1]).norm() / gap);
  }
  return fastest;
}

}  // namespace vomcts
