// Plugins that must be refused, one shared library each, selected by the
// macro its target defines (tests/plugin/CMakeLists.txt). Each stands for a
// mistake a user makes; loader_test.cpp and the CLI tests check the error.
#include <memory>
#include <stdexcept>

#include "core/plugin.hpp"

namespace {

class Idle final : public vomcts::Planner {
 public:
  const std::string& name() const override { return name_; }
  vomcts::PlanResult plan(const vomcts::Snapshot& s, vomcts::Rng&) override {
    return {{0.0, s.robot.heading}, {}};
  }

 private:
  std::string name_ = "idle";
};

[[maybe_unused]] vomcts::PlannerInfo idle(const std::string& name) {
  vomcts::PlannerInfo info;
  info.name = name;
  info.doc = "test plugin";
  info.make = [](const vomcts::Params&) { return std::make_unique<Idle>(); };
  return info;
}

}  // namespace

#if defined(VOMCTS_TEST_OLD_ABI)
// Built against "older headers": answers the handshake with another ABI
// version and fingerprint, as a plugin compiled before a bump would.
extern "C" __attribute__((visibility("default"))) void vomcts_plugin_register(
    VomctsPluginHandshake* h) {
  h->plugin_abi_version = vomcts::kPluginAbiVersion + 1;
  h->plugin_fingerprint = vomcts::plugin_abi_fingerprint() ^ 1;
  h->plugin_version = "0.1.9";
}
#elif defined(VOMCTS_TEST_NO_ENTRY)
// A shared library, but not a vomcts plugin: no entry point.
extern "C" __attribute__((visibility("default"))) int not_a_vomcts_plugin() { return 1; }
#elif defined(VOMCTS_TEST_CLASH)
// Takes the name of a built-in planner.
void register_planners(vomcts::PluginRegistrar& r) { r.add(idle("straight")); }
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_FACTORY_THROWS)
// Registers fine; building the planner throws.
void register_planners(vomcts::PluginRegistrar& r) {
  vomcts::PlannerInfo info = idle("throwing_factory");
  info.make = [](const vomcts::Params&) -> std::unique_ptr<vomcts::Planner> {
    throw std::runtime_error("out of coffee");
  };
  r.add(std::move(info));
}
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_REGISTER_THROWS)
void register_planners(vomcts::PluginRegistrar& r) {
  r.add(idle("never_registered"));
  throw std::runtime_error("cannot find my config file");
}
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_PARTLY_BAD)
// A good name and a bad one: neither may be registered (all or none).
void register_planners(vomcts::PluginRegistrar& r) {
  r.add(idle("half_good"));
  r.add(idle("bad name"));
}
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_PLAN_THROWS)
// Registers and builds fine; plan() throws at step 0 when the step's first
// draw is below fail_below (1: always; the hostile suite's sweep picks a
// value that fails one seed of 20). what: a std::exception or `throw 42`.
class Flaky final : public vomcts::Planner {
 public:
  Flaky(double fail_below, std::string what) : fail_below_(fail_below), what_(std::move(what)) {}
  const std::string& name() const override { return name_; }
  vomcts::PlanResult plan(const vomcts::Snapshot& s, vomcts::Rng& rng) override {
    if (s.step == 0 && rng.uniform() < fail_below_) {
      if (what_ == "int") throw 42;
      throw std::runtime_error("boom from plan");
    }
    return {{0.0, s.robot.heading}, {}};
  }

 private:
  double fail_below_;
  std::string what_;
  std::string name_ = "flaky";
};
void register_planners(vomcts::PluginRegistrar& r) {
  vomcts::PlannerInfo info = idle("flaky");
  info.params = {vomcts::ParamSpec::real("fail_below", 1.0, 0.0, 1.0, "plan() throws when the step-0 draw is below this"),
                 vomcts::ParamSpec::choice("what", "std", {"std", "int"}, "std: a std::runtime_error; int: throw 42")};
  info.make = [](const vomcts::Params& p) -> std::unique_ptr<vomcts::Planner> {
    return std::make_unique<Flaky>(p.real("fail_below"), p.text("what"));
  };
  r.add(std::move(info));
}
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_BAD_PARAM_NAME)
// A parameter name --set can never set (and rows would carry as a key).
void register_planners(vomcts::PluginRegistrar& r) {
  vomcts::PlannerInfo info = idle("odd_param");
  info.params = {vomcts::ParamSpec::real("a=b c", 1.0, 0.0, 2.0, "a name with = and a space")};
  r.add(std::move(info));
}
VOMCTS_PLUGIN(register_planners)
#elif defined(VOMCTS_TEST_DOC_CONTROL)
// A doc string with a terminal escape and a newline, printed by `planners`.
void register_planners(vomcts::PluginRegistrar& r) {
  vomcts::PlannerInfo info = idle("loud_doc");
  info.doc = "looks fine\x1b[2J\nuntil printed";
  r.add(std::move(info));
}
VOMCTS_PLUGIN(register_planners)
#else
#error "define one VOMCTS_TEST_* case"
#endif
