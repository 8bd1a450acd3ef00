#pragma once
// ParameterTable: a flat, named view of the fields of parameter structs, so that one list of
// names drives scenario files, `--param name=value`, `swarmplan strategies` and summary.json.
// A parameter struct exposes `void describe(ParameterTable&, const std::string& prefix)`, which
// binds each field by pointer; the table does not own the structs and must not outlive them.

#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace swarmplan {

class ParameterTable {
 public:
  using Value = std::variant<double*, int*, bool*, std::string*>;

  struct Entry {
    std::string name;  ///< dotted path, e.g. "rover.cruise_speed"
    Value value;
    std::string unit;  ///< "m", "m/s", "rad", "s", "Hz", "" ...
    std::string help;
    double min = -1e300;  ///< numeric range accepted by set()
    double max = 1e300;
  };

  void add(std::string name, double* v, std::string unit, std::string help, double min = -1e300,
           double max = 1e300);
  void add(std::string name, int* v, std::string unit, std::string help, double min = -1e300,
           double max = 1e300);
  void add(std::string name, bool* v, std::string help);
  void add(std::string name, std::string* v, std::string help);

  /// Parses `text` into the named parameter; throws UnknownNameError or InputError.
  void set(const std::string& name, const std::string& text);
  [[nodiscard]] bool has(const std::string& name) const;
  /// The current value as text (numbers with round-trip precision).
  [[nodiscard]] std::string get(const std::string& name) const;
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  /// Throws InputError for the first numeric parameter whose current value lies outside its
  /// range (or is not a number), the message starting with its name: "sonar.rate: must be in
  /// [0.001, 10000], got 0". The one place where values set in code meet the ranges.
  void requireInRange() const;

 private:
  const Entry* find(const std::string& name) const;
  std::vector<Entry> entries_;
};

/// Splits "name=value"; throws InputError when there is no '='.
std::pair<std::string, std::string> splitAssignment(const std::string& text);

}  // namespace swarmplan
