// vomcts._core.VectorCore: N episodes of one scenario stepped together by a
// C++ thread pool with the GIL released, their observations written in place
// into batched NumPy arrays (one row per episode, no Python object per
// episode per step). vomcts.VectorEnv (python/vomcts/_vector.py) wraps it as
// a gymnasium.vector.VectorEnv; the seed policy is Python's, which passes
// the seed each reset is to use.
#include "vector.hpp"

#include <cmath>
#include <exception>
#include <functional>

#include "convert.hpp"
#include "core/error.hpp"
#include "core/limits.hpp"
#include "sim/episode.hpp"
#include "thread_pool.hpp"

namespace vomcts::python {

namespace {

/// The outcome codes of the `outcome` array: -1 while running, else the
/// Outcome's value (vomcts.VectorEnv.OUTCOMES names them in this order).
constexpr std::int8_t kRunning = -1;

class VectorCore {
 public:
  VectorCore(ScenarioPtr scenario, int num_envs, int capacity, int threads, int max_steps)
      : scenario_(std::move(scenario)),
        n_(num_envs),
        k_(capacity > 0 ? capacity : default_capacity(*scenario_)),
        max_steps_(max_steps),
        pool_(threads),
        episodes_(static_cast<std::size_t>(num_envs)),
        errors_(static_cast<std::size_t>(num_envs)),
        needs_reset_(static_cast<std::size_t>(num_envs), 1) {
    VOMCTS_CHECK(num_envs >= 1, "VectorEnv: num_envs must be at least 1, got ", num_envs);
    VOMCTS_CHECK(threads >= 1, "VectorEnv: threads must be at least 1, got ", threads);
    const py::ssize_t n = n_, k = k_;
    add("robot_position", robot_position_, py::array_t<double>({n, py::ssize_t{2}}));
    add("robot_heading", robot_heading_, py::array_t<double>({n}));
    add("robot_speed", robot_speed_, py::array_t<double>({n}));
    add("robot_turn_rate", robot_turn_rate_, py::array_t<double>({n}));
    add("goal", goal_, py::array_t<double>({n, py::ssize_t{2}}));
    add("obstacle_positions", obstacle_positions_, py::array_t<double>({n, k, py::ssize_t{2}}));
    add("obstacle_radii", obstacle_radii_, py::array_t<double>({n, k}));
    add("obstacle_max_speeds", obstacle_max_speeds_, py::array_t<double>({n, k}));
    add("obstacle_ids", obstacle_ids_, py::array_t<std::int64_t>({n, k}));
    add("obstacle_mask", obstacle_mask_, py::array_t<bool>({n, k}));
    add("reward", reward_, py::array_t<double>({n}));
    add("terminated", terminated_, py::array_t<bool>({n}));
    add("truncated", truncated_, py::array_t<bool>({n}));
    add("episode_seed", episode_seed_, py::array_t<std::uint64_t>({n}));
    add("step", step_, py::array_t<std::int64_t>({n}));
    add("autoreset", autoreset_, py::array_t<bool>({n}));
    add("outcome", outcome_, py::array_t<std::int8_t>({n}));
    add("episode_hash", episode_hash_, py::array_t<std::uint64_t>({n}));
  }

  /// The arrays every call writes (the same objects for the core's life).
  py::dict arrays() const { return arrays_; }
  int num_envs() const { return n_; }
  int capacity() const { return k_; }
  int threads() const { return pool_.threads(); }

  /// Starts episode i with seeds[i], for every i.
  void reset(const py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>& seeds) {
    VOMCTS_CHECK(seeds.ndim() == 1 && seeds.shape(0) == n_, "VectorEnv.reset: ", n_, " seeds expected");
    const std::uint64_t* s = seeds.data();
    for (int i = 0; i < n_; ++i)
      VOMCTS_CHECK(s[i] <= static_cast<std::uint64_t>(limits::kMaxSeed), "VectorEnv.reset: seed ", s[i],
                   " of env ", i, " is above ", limits::kMaxSeed);
    run([&](int i) {
      start(i, s[i]);
      autoreset_[i] = false;
    });
  }

  /// One step of every episode (Gymnasium's next-step autoreset): an episode
  /// that ended at the previous step starts again with next_seeds[i]
  /// (its action ignored, reward 0, autoreset[i] true); the others step with
  /// actions[i], in the scenario's command semantics.
  void step(const py::array_t<double, py::array::c_style | py::array::forcecast>& actions,
            const py::array_t<std::uint64_t, py::array::c_style | py::array::forcecast>& next_seeds) {
    VOMCTS_CHECK(actions.ndim() == 2 && actions.shape(0) == n_ && actions.shape(1) == 2,
                 "VectorEnv.step: actions must have shape (", n_, ", 2)");
    VOMCTS_CHECK(next_seeds.ndim() == 1 && next_seeds.shape(0) == n_, "VectorEnv.step: ", n_, " seeds expected");
    const double* a = actions.data();
    const std::uint64_t* s = next_seeds.data();
    for (int i = 0; i < n_; ++i) {
      VOMCTS_CHECK(episodes_[static_cast<std::size_t>(i)], "VectorEnv.step() before reset()");
      if (!needs_reset_[static_cast<std::size_t>(i)] && !(std::isfinite(a[2 * i]) && std::isfinite(a[2 * i + 1])))
        throw py::value_error(detail::concat("VectorEnv.step: the action of env ", i, " must be finite, got (",
                                             a[2 * i], ", ", a[2 * i + 1], ")"));
    }
    const Kinematics model = scenario_model();
    run([&](int i) {
      const auto u = static_cast<std::size_t>(i);
      if (needs_reset_[u]) {
        start(i, s[i]);
        autoreset_[i] = true;
        return;
      }
      Episode& e = *episodes_[u];
      const StepRecord& st = e.step(PlanResult{command_of(model, a[2 * i], a[2 * i + 1]), {}});
      const bool terminated = e.last_event() != StepEvent::none;
      reward_[i] = st.reward;
      terminated_[i] = terminated;
      truncated_[i] = !terminated && e.done();
      autoreset_[i] = false;
      needs_reset_[u] = e.done() ? 1 : 0;
      if (e.done()) {
        const EpisodeSummary& sum = e.record().summary;
        outcome_[i] = static_cast<std::int8_t>(sum.outcome);
        episode_hash_[i] = sum.hash;
      }
      write(i, e);
    });
  }

 private:
  template <typename T>
  void add(const char* name, T*& data, py::array_t<T> a) {
    data = a.mutable_data();
    arrays_[name] = a;
  }

  Kinematics scenario_model() const {
    // Every episode of a scenario has its robot model; episode 0 says which.
    return episodes_.front()->problem().robot_limits.model;
  }

  /// Runs job(i) over the pool with the GIL released; the first error (by
  /// index, so the same whatever the thread count) is raised after.
  void run(const std::function<void(int)>& job) {
    for (std::exception_ptr& e : errors_) e = nullptr;
    {
      py::gil_scoped_release release;
      pool_.run(n_, [&](int i) {
        try {
          job(i);
        } catch (...) {
          errors_[static_cast<std::size_t>(i)] = std::current_exception();
        }
      });
    }
    for (const std::exception_ptr& e : errors_)
      if (e) std::rethrow_exception(e);
  }

  void start(int i, std::uint64_t seed) {
    RunOptions options;
    options.planner_name = "python";
    options.seed = seed;
    options.max_steps = max_steps_;
    options.keep_steps = false;  // summary and hash only: memory stays flat over long runs
    const auto u = static_cast<std::size_t>(i);
    episodes_[u] = std::make_unique<Episode>(*scenario_, options);
    needs_reset_[u] = 0;
    reward_[i] = 0.0;
    terminated_[i] = false;
    truncated_[i] = false;
    episode_seed_[i] = seed;
    outcome_[i] = kRunning;
    episode_hash_[i] = 0;
    write(i, *episodes_[u]);
  }

  void write(int i, const Episode& e) const {
    const Snapshot snap = e.snapshot();
    const std::size_t row = static_cast<std::size_t>(i), k = static_cast<std::size_t>(k_);
    write_observation(snap, k_,
                      ObservationRow{robot_position_ + 2 * row, robot_heading_ + row,
                                     robot_speed_ + row, robot_turn_rate_ + row,
                                     goal_ + 2 * row, obstacle_positions_ + 2 * k * row,
                                     obstacle_radii_ + k * row,
                                     obstacle_max_speeds_ + k * row,
                                     obstacle_ids_ + k * row,
                                     obstacle_mask_ + k * row});
    step_[i] = snap.step;
  }

  ScenarioPtr scenario_;
  const int n_;
  const int k_;
  const int max_steps_;
  ThreadPool pool_;
  std::vector<std::unique_ptr<Episode>> episodes_;
  std::vector<std::exception_ptr> errors_;
  /// Episode i ended at its last step (the next step starts it again).
  /// Bytes, not vector<bool>: each thread writes its own entries.
  std::vector<std::uint8_t> needs_reset_;
  py::dict arrays_;
  // The arrays' data (rows of n_ episodes), written in place by every call.
  double* robot_position_ = nullptr;
  double* robot_heading_ = nullptr;
  double* robot_speed_ = nullptr;
  double* robot_turn_rate_ = nullptr;
  double* goal_ = nullptr;
  double* obstacle_positions_ = nullptr;
  double* obstacle_radii_ = nullptr;
  double* obstacle_max_speeds_ = nullptr;
  std::int64_t* obstacle_ids_ = nullptr;
  bool* obstacle_mask_ = nullptr;
  double* reward_ = nullptr;
  bool* terminated_ = nullptr;
  bool* truncated_ = nullptr;
  std::uint64_t* episode_seed_ = nullptr;
  std::int64_t* step_ = nullptr;
  bool* autoreset_ = nullptr;
  std::int8_t* outcome_ = nullptr;
  std::uint64_t* episode_hash_ = nullptr;
};

}  // namespace

void bind_vector(py::module_& m) {
  py::class_<VectorCore>(m, "VectorCore", "N episodes stepped by a C++ thread pool (vomcts.VectorEnv)")
      .def(py::init<ScenarioPtr, int, int, int, int>(), py::arg("scenario"), py::arg("num_envs"),
           py::arg("obstacle_capacity") = 0, py::arg("threads") = 1, py::arg("max_steps") = 0)
      .def("reset", &VectorCore::reset, py::arg("seeds"))
      .def("step", &VectorCore::step, py::arg("actions"), py::arg("next_seeds"))
      .def_property_readonly("arrays", &VectorCore::arrays)
      .def_property_readonly("num_envs", &VectorCore::num_envs)
      .def_property_readonly("capacity", &VectorCore::capacity)
      .def_property_readonly("threads", &VectorCore::threads);
}

}  // namespace vomcts::python
