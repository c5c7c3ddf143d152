// vomcts._core: the C++ episode loop, planners, records and sweeps, seen
// from Python. Thin on purpose: every decision (world step, limits, reward,
// termination, hash, planner streams, sweep rows) is the C++ code the CLI
// runs; this file converts and releases the GIL around the long calls.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>

#include "convert.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "planners/registry.hpp"
#include "plugin/loader.hpp"
#include "sim/atomic_file.hpp"
#include "sim/episode.hpp"
#include "sim/expectation.hpp"
#include "sim/record.hpp"
#include "sim/scenario.hpp"
#include "sweep/merge.hpp"
#include "sweep/runner.hpp"
#include "sweep/spec.hpp"
#include "tools/run_setup.hpp"
#include "vector.hpp"
#ifdef VOMCTS_HAVE_RENDER
#include "render/gif.hpp"
#include "render/replay.hpp"
#endif

namespace vomcts::python {

namespace {

py::object types() { return py::module_::import("vomcts._types"); }

[[noreturn]] void raise_scenario_error(const Error& e) {
  PyErr_SetString(types().attr("ScenarioError").ptr(), e.what());
  throw py::error_already_set();
}

std::shared_ptr<Problem> problem_of(const Snapshot& snap) {
  auto p = std::make_shared<Problem>();
  p->spec = snap.spec();
  p->robot = snap.robot;
  p->robot.position = Vec2::Zero();
  p->robot.heading = 0.0;
  p->robot.speed = 0.0;
  p->robot.turn_rate = 0.0;
  return p;
}

/// The problem of `scenario`'s episode for (seed, max_steps), able to
/// rebuild itself (pickling).
std::shared_ptr<Problem> episode_problem(const ScenarioPtr& scenario, const Snapshot& snapshot,
                                         std::uint64_t seed, int max_steps) {
  std::shared_ptr<Problem> p = problem_of(snapshot);
  p->scenario = scenario;
  p->seed = seed;
  p->max_steps = max_steps;
  return p;
}

/// A Python value as the parameter text the CLI's --set takes.
std::string param_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::float_>(v)) return format_real(v.cast<double>());
  return py::str(v).cast<std::string>();
}

std::vector<std::string> assignments(const py::dict& params) {
  std::vector<std::string> out;
  for (const auto& [k, v] : params) out.push_back(py::str(k).cast<std::string>() + "=" + param_text(v));
  return out;
}

// ---------------------------------------------------------------- Env core

class EnvCore {
 public:
  EnvCore(ScenarioPtr scenario, int capacity)
      : scenario_(std::move(scenario)),
        capacity_(capacity > 0 ? capacity : default_capacity(*scenario_)) {}

  /// Starts the episode `vomcts run --seed seed` runs (the seed policy is
  /// vomcts.Env's, python/vomcts/__init__.py).
  py::tuple reset(std::uint64_t seed, int max_steps) {
    VOMCTS_CHECK(seed <= static_cast<std::uint64_t>(limits::kMaxSeed), "reset(seed=", seed,
                 "): a seed is an integer in [0, ", limits::kMaxSeed, "], as vomcts run --seed takes");
    seed_ = seed;
    RunOptions options;
    options.planner_name = "python";
    options.seed = seed_;
    options.max_steps = max_steps;
    max_steps_ = max_steps;
    episode_.reset();
    episode_ = std::make_unique<Episode>(*scenario_, options);
    snapshot_ = episode_->snapshot();
    problem_ = episode_problem(scenario_, snapshot_, seed_, max_steps_);
    py::dict info;
    info["episode_seed"] = seed_;
    info["step"] = 0;
    info["problem"] = problem_;
    info["max_steps"] = episode_->max_steps();
    return py::make_tuple(observation(), info);
  }

  py::tuple step(const py::handle& action_in) {
    if (!episode_) throw py::value_error("step() before reset()");
    if (episode_->done())
      throw py::value_error(detail::concat("step() after the episode ended (", episode_->steps(),
                                           " steps, outcome ", to_string(episode_->record().summary.outcome),
                                           "): call reset()"));
    const Action action = action_from_python(action_in, problem_->spec.robot_limits.model);
    const StepRecord* st = nullptr;
    {
      py::gil_scoped_release release;
      st = &episode_->step(PlanResult{action, {}});
      snapshot_ = episode_->snapshot();
    }
    const StepEvent event = episode_->last_event();
    const bool terminated = event != StepEvent::none;
    const bool truncated = !terminated && episode_->done();
    py::dict info;
    info["episode_seed"] = seed_;
    info["step"] = snapshot_.step;  // the returned observation's step: steps taken so far
    info["event"] = to_string(event);
    info["outcome"] = terminated || truncated ? py::str(to_string(episode_->record().summary.outcome))
                                              : py::object(py::none());
    py::list contacts;
    for (const ContactEvent& c : st->contacts) contacts.append(contact_to_python(c));
    info["contacts"] = contacts;
    info["executed"] = action_to_python(st->action);
    info["requested"] = st->requested ? py::object(action_to_python(*st->requested)) : py::object(py::none());
    info["warnings"] = st->warnings;
    info["removed"] = st->removed.size();
    info["distance_to_goal"] = (st->robot.position - problem_->spec.goal).norm();
    return py::make_tuple(observation(), st->reward, terminated, truncated, info);
  }

  /// The commands given since reset, as given (a clamped one as requested):
  /// reset(seed) and these steps rebuild the episode (pickling an Env).
  std::vector<std::tuple<double, double>> commands() {
    std::vector<std::tuple<double, double>> out;
    for (const StepRecord& st : record().steps) {
      const auto [a, b] = command_numbers(st.requested ? *st.requested : st.action);
      out.emplace_back(a, b);
    }
    return out;
  }

  std::uint64_t seed() const { return seed_; }
  int max_steps() const { return max_steps_; }
  py::object observation() const { return make_observation(snapshot_, problem_, capacity_, seed_); }

  const EpisodeRecord& record() {
    if (!episode_) throw py::value_error("no episode yet: call reset()");
    return episode_->record();
  }

  py::array_t<std::uint8_t> render(int width, int height, const std::string& overlays, bool header) {
#ifdef VOMCTS_HAVE_RENDER
    const EpisodeRecord& r = record();
    render::RenderOptions options;
    options.width = width;
    options.height = height;
    options.overlays = render::parse_overlays(overlays);
    options.header = header;
    if (!renderer_ || renderer_->options().width != width || renderer_->options().height != height ||
        renderer_->options().overlays != options.overlays || renderer_->options().header != header)
      renderer_ = std::make_unique<render::ReplayRenderer>(options);
    const render::Image& image = renderer_->frame(r, render::frame_count(r) - 1);
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
    return out;
#else
    (void)width, (void)height, (void)overlays, (void)header;
    throw Error("render(): vomcts was built without the renderer (VOMCTS_BUILD_RENDER=OFF)");
#endif
  }

  int capacity() const { return capacity_; }
  const Scenario& scenario() const { return *scenario_; }
  std::shared_ptr<Problem> problem() const { return problem_; }
  bool done() const { return episode_ && episode_->done(); }

 private:
  ScenarioPtr scenario_;
  int capacity_;
  std::uint64_t seed_ = 0;
  int max_steps_ = 0;  ///< reset's (0: the scenario's)
  std::unique_ptr<Episode> episode_;
  Snapshot snapshot_;
  std::shared_ptr<Problem> problem_;
#ifdef VOMCTS_HAVE_RENDER
  std::unique_ptr<render::ReplayRenderer> renderer_;
#endif
};

// ------------------------------------------------- C++ planners from Python

class CppPlanner {
 public:
  CppPlanner(const std::string& name, const Params& params)
      : name_(name), params_(params), planner_(vomcts::make_planner(name, params)) {}

  py::tuple plan(const py::handle& obs, const std::shared_ptr<Problem>& explicit_problem) {
    const std::shared_ptr<Problem> problem = observation_problem(obs, explicit_problem);
    Snapshot snap = snapshot_from_observation(obs, *problem);
    snap.episode_seed = py::cast<std::uint64_t>(obs[py::str("episode_seed")]);
    if (snap.step == 0) check_planner_supports(*planner_, name_, problem->spec.robot_limits.model, "");
    std::vector<std::string> warnings;
    PlanResult result;
    {
      py::gil_scoped_release release;
      // The episode loop's own rules (reset at step 0, the step's stream, the
      // guards): a manual loop makes the decisions `vomcts run` makes.
      result = plan_episode_step(*planner_, snap, warnings, &last_planning_time_);
    }
    last_stats_ = stats_to_python(result.stats);
    last_warnings_ = warnings;
    return action_to_python(result.action);
  }

  void reset() { planner_->reset(); }
  const std::string& name() const { return name_; }
  std::map<std::string, std::string> params() const { return params_.values(); }
  py::dict last_stats() const { return last_stats_; }
  std::vector<std::string> last_warnings() const { return last_warnings_; }
  double last_planning_time() const { return last_planning_time_; }

 private:
  std::string name_;
  Params params_;
  std::unique_ptr<Planner> planner_;
  py::dict last_stats_;
  std::vector<std::string> last_warnings_;
  double last_planning_time_ = 0.0;
};

// ------------------------------------------------- Python planners from C++

/// A Python object with plan(obs) -> (a, b) and optional reset(problem),
/// behind the C++ Planner interface, so the C++ episode loop and sweep
/// runner drive it like any other planner.
class PyPlanner : public Planner {
 public:
  PyPlanner(py::object object, std::string name, int capacity)
      : object_(std::move(object)), name_(std::move(name)), capacity_(capacity) {}
  ~PyPlanner() override {
    py::gil_scoped_acquire gil;
    object_ = py::object();
  }
  const std::string& name() const override { return name_; }
  void reset() override { reset_pending_ = true; }
  bool supports(Kinematics) const override { return true; }

  PlanResult plan(const Snapshot& snapshot, Rng&) override {
    py::gil_scoped_acquire gil;
    if (!problem_ || reset_pending_) problem_ = problem_of(snapshot);
    if (reset_pending_) {
      reset_pending_ = false;
      if (py::hasattr(object_, "reset")) object_.attr("reset")(problem_);
    }
    // The episode's seed and step as the episode loop has them, whoever
    // drives it (run_episode, a sweep cell, a sweep worker process).
    const py::object obs = make_observation(snapshot, problem_, capacity_, snapshot.episode_seed);
    const py::object out = object_.attr("plan")(obs);
    PlanResult result;
    const Kinematics model = snapshot.spec().robot_limits.model;
    py::sequence seq;
    if (!py::isinstance<py::sequence>(out) || py::len(out) != 2)
      throw py::value_error("planner '" + name_ + "': plan(obs) must return two numbers, got " +
                            py::repr(out).cast<std::string>());
    // Non-finite numbers go to the world, which refuses them (invalid_action), as for a C++ planner.
    result.action = command_of(model, py::cast<double>(out[py::int_(0)]), py::cast<double>(out[py::int_(1)]));
    if (py::hasattr(object_, "last_stats")) {
      const py::object stats = object_.attr("last_stats");
      if (py::isinstance<py::dict>(stats))
        for (const auto& [k, v] : stats.cast<py::dict>()) {
          // A Python planner's statistic names are its own (no declared constants there).
          const std::string key = py::str(k).cast<std::string>();
          result.stats.scalars.set(StatKey{key}, py::cast<double>(v));
        }
    }
    return result;
  }

 private:
  py::object object_;
  std::string name_;
  int capacity_;
  bool reset_pending_ = true;
  std::shared_ptr<Problem> problem_;
};

// ------------------------------------------------------------ output guard

/// Every file a scenario loaded in this process read (the scenario files and
/// their playback CSVs). write_gif gets frames, not an episode, so it cannot
/// name the episode's inputs: it keeps clear of all of these instead.
std::vector<std::string>& loaded_inputs() {
  static std::vector<std::string> inputs;
  return inputs;
}

ScenarioPtr note_inputs(ScenarioPtr scenario) {
  std::vector<std::string>& all = loaded_inputs();
  for (std::string& in : cli::scenario_inputs(scenario->path, *scenario))
    if (!in.empty() && std::find(all.begin(), all.end(), in) == all.end()) all.push_back(std::move(in));
  return scenario;
}

/// The CLI's output guard (cli::check_outputs) for one output named by a
/// Python call: not one of `inputs` (by device and inode, links followed),
/// not a folder or a device, its folder writable. An existing file is then
/// replaced by write_file_atomically, which keeps its mode and refuses a
/// read-only or hard-linked one.
void check_python_output(const std::string& call, const std::string& path,
                         const std::vector<std::string>& inputs) {
  VOMCTS_CHECK(!path.empty(), call, ": the path is empty");
  cli::check_outputs(inputs, {{call, path, false}});
}

ScenarioPtr scenario_from(const py::handle& scenario) {
  if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(scenario)).cast<std::string>();
    try {
      // load_checked_scenario's steps, keeping the text for pickling.
      RegressionFile file = load_regression_file(path);
      check_planner_blocks(file.scenario, file.cases);
      const std::string base = std::filesystem::path(path).parent_path().string();
      return note_inputs(keep_source(std::move(file.scenario),
                                     ScenarioSource{std::move(file.text), path, base.empty() ? "." : base}));
    } catch (const Error& e) {
      raise_scenario_error(e);
    }
  }
  return scenario.cast<ScenarioPtr>();
}

/// How many scenarios unpickled last scenario_from_source keeps alive.
constexpr std::size_t kRecentScenarios = 8;

/// A scenario from YAML text, checked as Scenario.from_yaml checks it (the
/// way a pickled scenario comes back). One of the last kRecentScenarios
/// results with the same source is returned as it is: an AsyncVectorEnv's
/// main process unpickles a Problem, and so its scenario, at every reset of
/// every worker, and parsing was 0.77 ms of that 1.27 ms.
ScenarioPtr scenario_from_source(ScenarioSource source) {
  // Called with the GIL held: the GIL guards the list. Newest first.
  static auto* recent = new std::vector<ScenarioPtr>;
  for (std::size_t i = 0; i < recent->size(); ++i) {
    const ScenarioPtr& s = (*recent)[i];
    const std::optional<ScenarioSource> src = scenario_source(*s);
    if (src && src->text == source.text && src->name == source.name && src->base_dir == source.base_dir) {
      ScenarioPtr hit = s;
      std::rotate(recent->begin(), recent->begin() + static_cast<std::ptrdiff_t>(i),
                  recent->begin() + static_cast<std::ptrdiff_t>(i) + 1);
      return hit;
    }
  }
  try {
    Scenario s = parse_scenario(source.text, source.name, source.base_dir);
    check_planner_blocks(s, {});
    ScenarioPtr made = note_inputs(keep_source(std::move(s), std::move(source)));
    recent->insert(recent->begin(), made);
    if (recent->size() > kRecentScenarios) recent->pop_back();
    return made;
  } catch (const Error& e) {
    raise_scenario_error(e);
  }
}

py::dict run_episode_py(const py::handle& scenario_in, const py::object& planner,
                        const py::dict& params, std::optional<std::uint64_t> seed, int max_steps,
                        const std::string& record_path, const std::string& gif_path,
                        const std::string& overlays, int capacity) {
  const ScenarioPtr scenario = scenario_from(scenario_in);
  RunOptions options;
  options.seed = seed ? *seed : scenario->episode.seed;
  options.max_steps = max_steps;
  options.keep_steps = !record_path.empty() || !gif_path.empty();
  std::unique_ptr<Planner> made;
  if (py::isinstance<py::str>(planner) || planner.is_none()) {
    const PlannerChoice choice = resolve_planner(
        *scenario, planner.is_none() ? std::string() : planner.cast<std::string>(), assignments(params));
    options.planner_name = choice.name;
    options.planner_params = choice.params;
    made = vomcts::make_planner(choice.name, choice.params);
  } else {
    if (!py::hasattr(planner, "plan"))
      throw py::type_error("run_episode: planner must be a registry name or an object with plan(obs)");
    if (py::len(params) > 0) throw py::value_error("run_episode: params= applies to registry planners only");
    std::string name = py::str(py::type::of(planner).attr("__name__")).cast<std::string>();
    if (py::hasattr(planner, "name") && py::isinstance<py::str>(planner.attr("name")))
      name = planner.attr("name").cast<std::string>();
    options.planner_name = name;
    made = std::make_unique<PyPlanner>(planner, name, capacity > 0 ? capacity : default_capacity(*scenario));
  }
  // The CLI's output guard: writable, not an input (the scenario or its data
  // files, by device and inode), not the same file twice.
  cli::check_outputs(cli::scenario_inputs(scenario->path, *scenario),
                     {{"record", record_path, false}, {"gif", gif_path, false}});
#ifdef VOMCTS_HAVE_RENDER
  std::unique_ptr<render::EpisodeFrames> frames;
  if (!gif_path.empty()) {
    render::RenderOptions ro;
    ro.overlays = render::parse_overlays(overlays);
    frames = std::make_unique<render::EpisodeFrames>(ro, true, false);
    options.on_step = frames->observer();
  }
#else
  (void)overlays;
  if (!gif_path.empty()) throw Error("run_episode: vomcts was built without the renderer");
#endif
  EpisodeRecord record;
  {
    py::gil_scoped_release release;
    record = vomcts::run_episode(*scenario, *made, options);
    made.reset();  // PyPlanner takes the GIL back to let go of its object
    OutputSet out;
    if (!record_path.empty()) out.stage(record_path, record_text(record));
#ifdef VOMCTS_HAVE_RENDER
    if (frames) {
      frames->finish(record);
      frames->stage(out, gif_path, "");
    }
#endif
    out.commit();
  }
  py::dict summary = summary_to_python(record);
  summary["planner"] = record.planner;
  summary["seed"] = record.seed;
  return summary;
}

// ------------------------------------------------------------------ sweeps

/// Registers `name` as a planner built by vomcts._core.python_factories[name]
/// (set by the caller before each sweep): the sweep runner then builds it per
/// episode through the registry like any other planner.
void register_python_planner(const std::string& name, const std::string& doc) {
  for (const PlannerInfo& p : planner_registry()) {
    if (p.name != name) continue;
    if (p.doc.rfind("[python] ", 0) == 0) return;  // registered by an earlier sweep
    throw Error(detail::concat("sweep: planner '", name, "' is already ",
                               p.plugin_file.empty() ? "a built-in planner" : "a plugin planner (" + p.plugin_file + ")",
                               ": give the Python planner another name"));
  }
  PlannerInfo info;
  info.name = name;
  info.doc = "[python] " + doc;
  info.make = [name](const Params&) -> std::unique_ptr<Planner> {
    py::gil_scoped_acquire gil;
    const py::dict factories = py::module_::import("vomcts._core").attr("python_factories");
    if (!factories.contains(name)) throw Error("sweep: no Python factory for planner '" + name + "'");
    py::object object = factories[py::str(name)]();
    if (!py::hasattr(object, "plan"))
      throw Error("sweep: the factory of '" + name + "' returned an object without plan(obs)");
    return std::make_unique<PyPlanner>(std::move(object), name, 0);
  };
  register_planner(std::move(info));
}

py::dict run_sweep_py(const std::string& spec, const std::string& out, int jobs, int shard_index,
                      int shard_count, bool progress, bool fail_fast, bool retry_failed) {
  SweepStats stats;
  {
    py::gil_scoped_release release;
    const Sweep sweep = load_sweep(spec);
    SweepOptions options;
    options.out_dir = out;
    options.jobs = jobs;
    options.shard_index = shard_index;
    options.shard_count = shard_count;
    options.progress = progress;
    options.fail_fast = fail_fast;
    options.retry_failed = retry_failed;
    stats = run_sweep(sweep, options);
  }
  py::dict d;
  d["cells"] = stats.cells;
  d["already_done"] = stats.already_done;
  d["ran"] = stats.ran;
  d["failed"] = stats.failed;
  d["failed_before"] = stats.failed_before;
  d["stale_rows"] = stats.stale_rows;
  d["seconds"] = stats.seconds;
  return d;
}

}  // namespace

}  // namespace vomcts::python

PYBIND11_MODULE(_core, m) {
  using namespace vomcts;
  using namespace vomcts::python;
  m.doc() = "vomcts C++ core (episode loop, planners, records, sweeps)";
  m.attr("__version__") = VOMCTS_VERSION;
  m.attr("python_factories") = py::dict();
  m.attr("MAX_SEED") = limits::kMaxSeed;  // the largest episode seed (vomcts run --seed)
  bind_vector(m);

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      PyErr_SetString(types().attr("Error").ptr(), e.what());
    }
  });

  py::class_<Scenario, std::shared_ptr<Scenario>>(m, "Scenario")
      .def_static(
          "load",
          [](const py::object& path) { return scenario_from(path); },
          py::arg("path"), "Loads and checks a scenario file as `vomcts run` does (ScenarioError on bad input).")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& name, const std::string& base_dir) {
            return scenario_from_source(ScenarioSource{text, name, base_dir});
          },
          py::arg("text"), py::arg("name") = "<yaml>", py::arg("base_dir") = ".",
          "A scenario from YAML text; `name` stands in for the file name in errors.")
      .def_property_readonly("path", [](const Scenario& s) { return s.path; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.episode.seed; })
      .def_property_readonly("max_steps", [](const Scenario& s) { return s.episode.max_steps; })
      .def_property_readonly("dt", [](const Scenario& s) { return s.episode.dt; })
      .def_property_readonly("obstacle_capacity", [](const Scenario& s) { return default_capacity(s); })
      .def("__repr__", [](const Scenario& s) { return "<vomcts.Scenario " + (s.path.empty() ? "<yaml>" : s.path) + ">"; })
      // Immutable from Python: a copy is the same object.
      .def("__copy__", [](const ScenarioPtr& s) { return s; })
      .def("__deepcopy__", [](const ScenarioPtr& s, const py::object&) { return s; }, py::arg("memo"))
      .def(py::pickle(
          [](const Scenario& s) {
            const std::optional<ScenarioSource> src = scenario_source(s);
            if (!src) throw py::type_error("this Scenario was not loaded from a file or text: it cannot be pickled");
            return py::make_tuple(py::bytes(src->text), src->name, src->base_dir);
          },
          [](const py::tuple& t) {
            if (py::len(t) != 3) throw py::value_error("Scenario.__setstate__: expected (text, name, base_dir)");
            return scenario_from_source(
                ScenarioSource{t[0].cast<std::string>(), t[1].cast<std::string>(), t[2].cast<std::string>()});
          }),
          "Pickles as its YAML text, name and base folder (playback files are read again from there).");

  py::class_<Problem, std::shared_ptr<Problem>>(m, "Problem", "The static problem of an episode.")
      .def_property_readonly("map_min", [](const Problem& p) { return std::array<double, 2>{p.spec.map.min.x(), p.spec.map.min.y()}; })
      .def_property_readonly("map_max", [](const Problem& p) { return std::array<double, 2>{p.spec.map.max.x(), p.spec.map.max.y()}; })
      .def_property_readonly("walls", [](const Problem& p) {
        py::array_t<double> w({static_cast<py::ssize_t>(p.spec.walls.size()), py::ssize_t{4}});
        double* d = w.mutable_data();
        for (const Segment& s : p.spec.walls) {
          *d++ = s.a.x(); *d++ = s.a.y(); *d++ = s.b.x(); *d++ = s.b.y();
        }
        return w;
      }, "(W, 4): x0, y0, x1, y1 per wall, the 4 borders first")
      .def_property_readonly("goal", [](const Problem& p) { return std::array<double, 2>{p.spec.goal.x(), p.spec.goal.y()}; })
      .def_property_readonly("goal_tolerance", [](const Problem& p) { return p.spec.reward.goal_tolerance; })
      .def_property_readonly("dt", [](const Problem& p) { return p.spec.dt; })
      .def_property_readonly("max_steps", [](const Problem& p) { return p.spec.max_steps; })
      .def_property_readonly("gamma", [](const Problem& p) { return p.spec.reward.gamma; })
      .def_property_readonly("kinematics", [](const Problem& p) { return std::string(to_string(p.spec.robot_limits.model)); })
      .def_property_readonly("robot_radius", [](const Problem& p) { return p.robot.radius; })
      .def_property_readonly("robot_max_speed", [](const Problem& p) { return p.robot.max_speed; })
      .def_property_readonly("robot_min_speed", [](const Problem& p) { return p.robot.min_speed; })
      .def_property_readonly("robot_max_turn_rate", [](const Problem& p) { return p.robot.max_turn_rate; })
      .def_property_readonly("wheel_base", [](const Problem& p) { return p.spec.robot_limits.wheel_base; })
      .def_property_readonly("max_wheel_speed", [](const Problem& p) { return p.spec.robot_limits.max_wheel_speed; })
      .def("__repr__", [](const Problem& p) {
        std::ostringstream s;
        s << "<vomcts.Problem " << to_string(p.spec.robot_limits.model) << " goal=(" << p.spec.goal.x() << ", "
          << p.spec.goal.y() << ") dt=" << p.spec.dt << " max_steps=" << p.spec.max_steps << ">";
        return s.str();
      })
      .def("__copy__", [](const std::shared_ptr<Problem>& p) { return p; })
      .def("__deepcopy__", [](const std::shared_ptr<Problem>& p, const py::object&) { return p; }, py::arg("memo"))
      .def(py::pickle(
          [](const Problem& p) {
            if (!p.scenario)
              throw py::type_error(
                  "this Problem was made by the C++ loop for a Python planner: it cannot be pickled "
                  "(the Problem of an Env can)");
            return py::make_tuple(p.scenario, p.seed, p.max_steps);
          },
          [](const py::tuple& t) {
            if (py::len(t) != 3) throw py::value_error("Problem.__setstate__: expected (scenario, seed, max_steps)");
            const auto scenario = t[0].cast<ScenarioPtr>();
            RunOptions options;
            options.seed = t[1].cast<std::uint64_t>();
            options.max_steps = t[2].cast<int>();
            options.keep_steps = false;
            const Episode episode(*scenario, options);
            return episode_problem(scenario, episode.snapshot(), options.seed, options.max_steps);
          }),
          "Pickles as (scenario, episode seed, step limit) and is rebuilt from them.");

  py::class_<EnvCore>(m, "EnvCore")
      .def(py::init([](const py::object& scenario, int capacity) {
             return std::make_unique<EnvCore>(scenario_from(scenario), capacity);
           }),
           py::arg("scenario"), py::arg("obstacle_capacity") = 0)
      .def("reset", &EnvCore::reset, py::arg("seed"), py::arg("max_steps") = 0)
      .def("commands", &EnvCore::commands)
      .def_property_readonly("seed", &EnvCore::seed)
      .def_property_readonly("max_steps", &EnvCore::max_steps)
      .def("step", &EnvCore::step, py::arg("action"))
      .def("observation", &EnvCore::observation)
      .def("record", [](EnvCore& e) { return record_to_python(e.record()); })
      .def("save_record", [](EnvCore& e, const std::string& path) {
        check_python_output("save_record", path, cli::scenario_inputs(e.scenario().path, e.scenario()));
        write_record(e.record(), path);
      })
      .def("episode_hash", [](EnvCore& e) { return hash_hex(e.record().summary.hash); })
      .def("summary", [](EnvCore& e) { return summary_to_python(e.record()); })
      .def("render", &EnvCore::render, py::arg("width") = 640, py::arg("height") = 640, py::arg("overlays") = "",
           py::arg("header") = true)
      .def_property_readonly("capacity", &EnvCore::capacity)
      .def_property_readonly("problem", &EnvCore::problem)
      .def_property_readonly("done", &EnvCore::done);

  py::class_<CppPlanner>(m, "Planner", "A C++ planner from the registry (vomcts.make_planner).")
      .def("plan", &CppPlanner::plan, py::arg("obs"), py::arg("problem") = nullptr,
           "(a, b) for this observation, drawn from the stream the CLI's loop gives this step")
      .def("reset", &CppPlanner::reset)
      .def_property_readonly("name", &CppPlanner::name)
      .def_property_readonly("params", &CppPlanner::params)
      .def_property_readonly("last_stats", &CppPlanner::last_stats)
      .def_property_readonly("last_warnings", &CppPlanner::last_warnings)
      .def_property_readonly("last_planning_time", &CppPlanner::last_planning_time);

  m.def("make_planner", [](const std::string& name, const py::kwargs& kwargs) {
    Params params = default_params(name);
    for (const std::string& a : assignments(kwargs)) params.set_assignment(a);
    return std::make_unique<CppPlanner>(name, params);
  }, py::arg("name"));

  m.def("planners", [] {
    py::list out;
    for (const PlannerInfo& info : planner_registry()) {
      py::list params;
      for (const ParamSpec& p : info.params) {
        py::dict d;
        d["name"] = p.name;
        d["type"] = param_type_name(p.type);
        d["default"] = p.default_value;
        if (p.type == ParamType::real || p.type == ParamType::integer)
          d["range"] = py::make_tuple(p.min, p.max);
        if (p.type == ParamType::choice) d["choices"] = p.choices;
        d["doc"] = p.doc;
        params.append(d);
      }
      py::dict d;
      d["name"] = info.name;
      d["doc"] = info.doc;
      d["params"] = params;
      d["plugin"] = info.plugin_file.empty() ? py::object(py::none()) : py::str(info.plugin_file);
      out.append(d);
    }
    return out;
  });

  m.def("load_plugins", [](const std::vector<std::string>& paths) { load_plugins(paths); });
  m.def("run_episode", &run_episode_py, py::arg("scenario"), py::arg("planner"), py::arg("params"),
        py::arg("seed"), py::arg("max_steps"), py::arg("record"), py::arg("gif"), py::arg("overlays"),
        py::arg("obstacle_capacity"));
  m.def("register_python_planner", &register_python_planner, py::arg("name"), py::arg("doc"));
  m.def("run_sweep", &run_sweep_py, py::arg("spec"), py::arg("out"), py::arg("jobs"),
        py::arg("shard_index") = 1, py::arg("shard_count") = 1, py::arg("progress") = false,
        py::arg("fail_fast") = false, py::arg("retry_failed") = false);
  // For bench/python_bench.py: the same episodes as an Env loop of constant
  // commands, stepped from C++ only, so the difference is the binding's cost.
  m.def("bench_world_steps", [](const py::object& scenario_in, const std::vector<std::uint64_t>& seeds,
                                int max_steps, double a, double b) {
    const ScenarioPtr scenario = scenario_from(scenario_in);
    py::gil_scoped_release release;
    long steps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::uint64_t seed : seeds) {
      RunOptions options;
      options.seed = seed;
      options.max_steps = max_steps;
      Episode episode(*scenario, options);
      const Action action = command_of(episode.problem().robot_limits.model, a, b);
      while (!episode.done()) {
        episode.step(PlanResult{action, {}});
        (void)episode.snapshot();
        ++steps;
      }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::make_tuple(steps, seconds);
  });
  m.def("write_gif", [](const std::vector<py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>>& frames,
                        const std::string& path, int delay_cs) {
    check_python_output("write_gif", path, loaded_inputs());
#ifdef VOMCTS_HAVE_RENDER
    VOMCTS_CHECK(!frames.empty(), "write_gif: no frames");
    const auto& first = frames.front();
    VOMCTS_CHECK(first.ndim() == 3 && first.shape(2) == 3, "write_gif: frames must be H x W x 3 uint8 arrays");
    const int h = static_cast<int>(first.shape(0)), w = static_cast<int>(first.shape(1));
    render::GifEncoder gif(w, h);
    for (const auto& f : frames) {
      VOMCTS_CHECK(f.ndim() == 3 && f.shape(0) == h && f.shape(1) == w && f.shape(2) == 3,
                   "write_gif: every frame must be ", h, " x ", w, " x 3");
      render::Image image(w, h);
      std::memcpy(image.rgb.data(), f.data(), image.rgb.size());
      gif.add_frame(image, delay_cs);
    }
    write_file_atomically(path, gif.finish());
#else
    (void)frames, (void)path, (void)delay_cs;
    throw Error("write_gif: vomcts was built without the renderer");
#endif
  }, py::arg("frames"), py::arg("path"), py::arg("delay_cs") = 10,
     "Writes H x W x 3 uint8 frames (e.g. Env.render()) as a looping GIF, atomically.");
  m.def("merge_runs", [](const std::vector<std::string>& inputs, const std::string& out) {
    py::gil_scoped_release release;
    const MergeStats s = merge_runs(inputs, out);
    return std::make_tuple(s.rows, s.duplicates, s.torn_tails);
  });
}
