// A well-formed strategy with a schema of every kind of parameter. Built under several names and
// flags (TEST_PLUGIN_NAME, TEST_PLUGIN_VERSION, TEST_PLUGIN_REQUIRES, OPSPACE_INTERFACE_VERSION,
// OPSPACE_ABI_TAG) to make the libraries the host must accept or refuse.
#include <stdexcept>

#include "opspace/math/error.hpp"
#include "opspace/plugin/register.hpp"

#ifndef TEST_PLUGIN_NAME
#define TEST_PLUGIN_NAME "test_good"
#endif
#ifndef TEST_PLUGIN_VERSION
#define TEST_PLUGIN_VERSION "1.0.0"
#endif

namespace {

class TestGood final : public opspace::Strategy {
 public:
#ifdef TEST_PLUGIN_REQUIRES
  static constexpr const char* kRequires = TEST_PLUGIN_REQUIRES;
#endif
  static opspace::ParamSchema schema() {
    opspace::ParamSchema s;
    s.addDouble("gain", 1.0, "1/s", 0.0, 10.0, "Scale of the returned torque");
    s.addChoice("mode", "a", {"a", "b"}, "Mode reported in the output");
    s.addVector("offset", {0.0, 0.0, 0.0}, 3, "N m", -5.0, 5.0, "Added to tau[0..2]");
    s.addInt("count", 2, 0, 100, "An integer");
    s.addBool("verbose", false, "A flag");
    s.addChoice("fail", "none", {"none", "runtime", "config"}, "Make configure throw");
    return s;
  }

  void configure(const opspace::Params& p, const opspace::Model& /*model*/) override {
    const std::string& fail = p.getString("fail");
    if (fail == "runtime") throw std::runtime_error("asked to fail");
    if (fail == "config") throw opspace::ConfigError("test.yaml:3: key 'fail': asked to fail");
    gain_ = p.getDouble("gain");
    mode_ = p.getString("mode") == "a" ? "mode_a" : "mode_b";
    const auto& o = p.getVector("offset");
    for (int i = 0; i < 3; ++i) offset_[i] = o[static_cast<std::size_t>(i)];
  }

  void decide(const opspace::DecisionInput&, opspace::StrategyDecision&) override {}
  void compute(const opspace::StrategyInput& in, opspace::StrategyOutput& out) override {
    out.tau = gain_ * in.data.g;
    out.tau.head<3>() += offset_;
    out.mode = mode_;
  }

 private:
  double gain_ = 0.0;
  const char* mode_ = "";
  opspace::Vec3 offset_ = opspace::Vec3::Zero();
};

}  // namespace

OPSPACE_REGISTER_STRATEGY(TestGood, TEST_PLUGIN_NAME, TEST_PLUGIN_VERSION,
                          "Test strategy: tau = gain g + offset")
