// Plugins that fail in the ways an author's code can (the audit of session 21): a
// constructor that throws something that is not a std::exception, or a std one; a
// bridge whose force is not a number, or repulsive; statistics columns that another
// column already names or that a CSV header cannot hold; a module whose compute throws.
// The loading test builds each through the registry and checks the sentence it gets.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <pendular/bridge_model.hpp>
#include <pendular/parameters.hpp>
#include <pendular/plugin_api.hpp>
#include <pendular/statistics_module.hpp>

namespace {

// A bridge of fixed rupture distance whose force is `Force` (a class per behaviour:
// the registry makes each by name).
class FixedBridge : public pendular::BridgeModel {
 public:
  explicit FixedBridge(double force) : force_(force) {}
  void prepare(const pendular::CapillaryConditions&, const pendular::RadiusRange&) override {}
  pendular::BridgePair pair(double r1, double r2) const override {
    pendular::BridgePair p;
    p.rupture_distance = 1e-6;
    p.r1 = r1;
    p.r2 = r2;
    return p;
  }
  pendular::BridgeState evaluate(const pendular::BridgePair& p, double gap) const override {
    pendular::BridgeState s;
    s.exists = gap <= p.rupture_distance;
    s.gap = gap;
    s.force = s.exists ? force_ : 0.0;
    s.has_geometry = false;
    return s;
  }

 private:
  double force_;
};

class ThrowsIntBridge : public FixedBridge {
 public:
  explicit ThrowsIntBridge(const pendular::ParameterSet&) : FixedBridge(1e-6) { throw 42; }
  static std::string summary() { return "test: a constructor that throws an int"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

class ThrowsStdBridge : public FixedBridge {
 public:
  explicit ThrowsStdBridge(const pendular::ParameterSet&) : FixedBridge(1e-6) {
    throw std::runtime_error("fails on purpose");
  }
  static std::string summary() { return "test: a constructor that throws std::runtime_error"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

class NanBridge : public FixedBridge {
 public:
  explicit NanBridge(const pendular::ParameterSet&) : FixedBridge(std::numeric_limits<double>::quiet_NaN()) {}
  static std::string summary() { return "test: a force that is not a number"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

class RepulsiveBridge : public FixedBridge {
 public:
  explicit RepulsiveBridge(const pendular::ParameterSet&) : FixedBridge(-1e-6) {}
  static std::string summary() { return "test: a repulsive force"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

// A statistics module of one column, named by the class.
class OneColumn : public pendular::StatisticsModule {
 public:
  explicit OneColumn(std::string name) : name_(std::move(name)) {}
  std::vector<pendular::StatisticsColumn> columns() const override { return {{name_, "", true, false}}; }
  pendular::StatisticsResult compute(const pendular::InteractionState&) const override {
    pendular::StatisticsResult r;
    r.scalars = {1.0};
    return r;
  }

 private:
  std::string name_;
};

class ColumnP : public OneColumn {
 public:
  explicit ColumnP(const pendular::ParameterSet&) : OneColumn("p") {}
  static std::string summary() { return "test: a column the state's columns already name"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

class ColumnComma : public OneColumn {
 public:
  explicit ColumnComma(const pendular::ParameterSet&) : OneColumn("a,b") {}
  static std::string summary() { return "test: a column name with a comma"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
};

class ComputeThrows : public OneColumn {
 public:
  explicit ComputeThrows(const pendular::ParameterSet&) : OneColumn("test_value") {}
  static std::string summary() { return "test: a compute that throws an int"; }
  static std::vector<pendular::ParameterSpec> parameters() { return {}; }
  pendular::StatisticsResult compute(const pendular::InteractionState&) const override { throw 42; }
};

}  // namespace

PENDULAR_PLUGIN_LIBRARY()
PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, ThrowsIntBridge, "test-ctor-throws-int");
PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, ThrowsStdBridge, "test-ctor-throws-std");
PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, NanBridge, "test-nan-force");
PENDULAR_REGISTER_PLUGIN(pendular::BridgeModel, RepulsiveBridge, "test-repulsive");
PENDULAR_REGISTER_PLUGIN(pendular::StatisticsModule, ColumnP, "test-column-p");
PENDULAR_REGISTER_PLUGIN(pendular::StatisticsModule, ColumnComma, "test-column-comma");
PENDULAR_REGISTER_PLUGIN(pendular::StatisticsModule, ComputeThrows, "test-compute-throws");
