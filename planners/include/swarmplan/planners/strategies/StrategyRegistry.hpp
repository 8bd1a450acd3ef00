#pragma once
// StrategyRegistry: search strategies by name. Built explicitly by whoever needs it (the CLI
// calls builtinStrategies()); there is no static self-registration. The registry and its
// entries are immutable once built, so one registry may be shared by any number of threads:
// a run takes a copy of a strategy's default parameters (StrategyParameters), changes it
// ("strategy.NAME=VALUE" assignments from scenario files and --param) and hands it to the
// factory with each rover's setup. Ground truth (CubeOracle) reaches only the factories that
// say they need it (the `oracle` bound).

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "swarmplan/maps/Errors.hpp"
#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/planners/strategies/SearchStrategy.hpp"

namespace swarmplan {

/// "strategy.NAME=VALUE" assignments (the prefix optional), in the order they apply.
using StrategyAssignments = std::vector<std::pair<std::string, std::string>>;

/// One strategy's parameter values: a value type (clone) that binds into a ParameterTable.
class StrategyParameters {
 public:
  virtual ~StrategyParameters() = default;
  virtual void describe(ParameterTable& table, const std::string& prefix) = 0;
  [[nodiscard]] virtual std::unique_ptr<StrategyParameters> clone() const = 0;
};

/// The values of a parameter struct P (with P::describe) as StrategyParameters.
template <class P>
class StrategyParameterValues final : public StrategyParameters {
 public:
  explicit StrategyParameterValues(P values) : values(std::move(values)) {}
  void describe(ParameterTable& table, const std::string& prefix) override {
    values.describe(table, prefix);
  }
  [[nodiscard]] std::unique_ptr<StrategyParameters> clone() const override {
    return std::make_unique<StrategyParameterValues>(values);
  }
  P values;
};

class StrategyEntry {
 public:
  virtual ~StrategyEntry() = default;
  [[nodiscard]] virtual const std::string& name() const = 0;
  [[nodiscard]] virtual const std::string& description() const = 0;
  /// A copy of the strategy's default parameters.
  [[nodiscard]] virtual std::unique_ptr<StrategyParameters> defaults() const = 0;
  /// The defaults with `assignments` applied in order; throws UnknownNameError for a name the
  /// strategy does not have and InputError for a value out of its range, both naming it.
  [[nodiscard]] std::unique_ptr<StrategyParameters> parameters(
      const StrategyAssignments& assignments) const;
  /// The names of its parameters, "strategy." included.
  [[nodiscard]] std::vector<std::string> parameterNames() const;
  /// Whether make() needs the simulator's ground truth (only the `oracle` bound).
  [[nodiscard]] virtual bool needsGroundTruth() const { return false; }
  /// Builds one rover's strategy with `parameters` (from defaults() or parameters() of this
  /// entry). `groundTruth` is read only by an entry that needsGroundTruth(), which throws
  /// InputError without it.
  [[nodiscard]] virtual std::unique_ptr<SearchStrategy> make(
      const StrategySetup& setup, const StrategyParameters& parameters,
      const CubeOracle* groundTruth = nullptr) const = 0;
};

/// An entry for a strategy type S constructed as S(const StrategySetup&, const P&), or, with
/// `NeedsTruth`, as S(const StrategySetup&, const P&, const CubeOracle&).
template <class S, class P, bool NeedsTruth = false>
class TypedStrategyEntry final : public StrategyEntry {
 public:
  TypedStrategyEntry(std::string name, std::string description, P params = {})
      : name_(std::move(name)), description_(std::move(description)), defaults_(params) {}
  const std::string& name() const override { return name_; }
  const std::string& description() const override { return description_; }
  std::unique_ptr<StrategyParameters> defaults() const override {
    return std::make_unique<StrategyParameterValues<P>>(defaults_);
  }
  bool needsGroundTruth() const override { return NeedsTruth; }
  std::unique_ptr<SearchStrategy> make(const StrategySetup& setup,
                                       const StrategyParameters& parameters,
                                       const CubeOracle* groundTruth = nullptr) const override {
    const auto* values = dynamic_cast<const StrategyParameterValues<P>*>(&parameters);
    if (values == nullptr)
      throw std::invalid_argument("strategy '" + name_ + "': parameters of another strategy");
    if constexpr (NeedsTruth) {
      if (groundTruth == nullptr)
        throw InputError(name_ +
                         ": needs the simulator's ground truth (an upper bound for simulation "
                         "only)");
      return std::make_unique<S>(setup, values->values, *groundTruth);
    } else {
      (void)groundTruth;
      return std::make_unique<S>(setup, values->values);
    }
  }

 private:
  std::string name_;
  std::string description_;
  P defaults_;
};

class StrategyRegistry {
 public:
  void add(std::unique_ptr<StrategyEntry> entry);
  /// Throws UnknownNameError listing the known names.
  [[nodiscard]] const StrategyEntry& get(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<const StrategyEntry>> entries_;
};

/// Every strategy swarmplan ships, registered explicitly.
[[nodiscard]] StrategyRegistry builtinStrategies();

}  // namespace swarmplan
