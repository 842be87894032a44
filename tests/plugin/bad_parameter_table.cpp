// A library whose plugin's parameter table is wrong (built twice: a name given twice,
// PENDULAR_TEST_TWICE; a default outside its own range, otherwise): refused as it loads.
#include <string>
#include <vector>

#include <pendular/bridge_model.hpp>
#include <pendular/parameters.hpp>
#include <pendular/plugin_api.hpp>

namespace {

class BadTableBridge : public pendular::BridgeModel {
 public:
  explicit BadTableBridge(const pendular::ParameterSet&) {}
  static std::string summary() { return "test: a parameter table its loader refuses"; }
  static std::vector<pendular::ParameterSpec> parameters() {
#ifdef PENDULAR_TEST_TWICE
    return {pendular::ParameterSpec::real("x", "1").defaults_to(1.0),
            pendular::ParameterSpec::real("x", "1").defaults_to(2.0)};
#else
    return {pendular::ParameterSpec::real("x", "1").defaults_to(5.0).at_most(1.0)};
#endif
  }
  void prepare(const pendular::CapillaryConditions&, const pendular::RadiusRange&) override {}
  pendular::BridgePair pair(double, double) const override { return {}; }
  pendular::BridgeState evaluate(const pendular::BridgePair&, double) const override { return {}; }
};

}  // namespace

PENDULAR_PLUGIN_LIBRARY()
PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, BadTableBridge, "test-bad-table");
