#pragma once
// StrategyRegistry: search strategies by name. Built explicitly by whoever needs it (the CLI
// calls builtinStrategies()); there is no static self-registration. Each entry owns one
// parameter set, bound into a ParameterTable under "strategy." so that scenario files and
// `--param strategy.NAME=VALUE` can change it before rovers are built.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarmplan/maps/Parameters.hpp"
#include "swarmplan/planners/SearchStrategy.hpp"

namespace swarmplan {

class StrategyEntry {
 public:
  virtual ~StrategyEntry() = default;
  [[nodiscard]] virtual const std::string& name() const = 0;
  [[nodiscard]] virtual const std::string& description() const = 0;
  /// Binds this strategy's parameters into `table` under `prefix`.
  virtual void describe(ParameterTable& table, const std::string& prefix) = 0;
  /// Builds one rover's strategy with the current parameters.
  [[nodiscard]] virtual std::unique_ptr<SearchStrategy> make(const StrategySetup& setup) const = 0;
};

/// An entry for a strategy type S constructed as S(const StrategySetup&, const P&).
template <class S, class P>
class TypedStrategyEntry final : public StrategyEntry {
 public:
  TypedStrategyEntry(std::string name, std::string description, P params = {})
      : name_(std::move(name)), description_(std::move(description)), params_(params) {}
  const std::string& name() const override { return name_; }
  const std::string& description() const override { return description_; }
  void describe(ParameterTable& table, const std::string& prefix) override {
    params_.describe(table, prefix);
  }
  std::unique_ptr<SearchStrategy> make(const StrategySetup& setup) const override {
    return std::make_unique<S>(setup, params_);
  }

 private:
  std::string name_;
  std::string description_;
  P params_;
};

class StrategyRegistry {
 public:
  void add(std::unique_ptr<StrategyEntry> entry);
  /// Throws UnknownNameError listing the known names.
  [[nodiscard]] StrategyEntry& get(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> names() const;

 private:
  std::vector<std::unique_ptr<StrategyEntry>> entries_;
};

/// Every strategy swarmplan ships, registered explicitly.
[[nodiscard]] StrategyRegistry builtinStrategies();

}  // namespace swarmplan
