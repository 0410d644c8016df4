// SPDX-License-Identifier: MIT
// Planner parameters declared as data: the GUI builds its panel and the command line its options
// from the same table. Values travel as text so that CLI, GUI, scenario files and reports share them.
#pragma once

#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace bd {

struct ParameterSpec {
  enum class Type { Int, Double, Bool, Choice };

  std::string name;  // e.g. "block", "fill", "population"
  Type type = Type::Double;
  double minimum = 0.0;  // Int and Double: inclusive range
  double maximum = 0.0;
  std::string defaultValue;          // as text: "10", "0.5", "true", "paper"
  std::vector<std::string> choices;  // Choice only
  std::string description;           // one line, used as the tooltip and in --help
};

using ParameterSpecs = std::vector<ParameterSpec>;

// Name -> value as text. A missing entry means the spec's default.
class ParameterSet {
 public:
  ParameterSet() = default;
  explicit ParameterSet(std::map<std::string, std::string> values) : m_values(std::move(values)) {}
  ParameterSet(std::initializer_list<std::pair<const std::string, std::string>> values)
      : m_values(values) {}

  void set(const std::string& name, const std::string& value) { m_values[name] = value; }
  bool has(const std::string& name) const { return m_values.count(name) != 0; }
  std::optional<std::string> raw(const std::string& name) const;
  const std::map<std::string, std::string>& values() const { return m_values; }

  friend bool operator==(const ParameterSet&, const ParameterSet&) = default;

 private:
  std::map<std::string, std::string> m_values;
};

// Checks every value in `set` against `specs`; returns the first problem ("population: 0 is below
// the minimum 5"), or nothing when all values are valid. Unknown names are errors too.
std::optional<std::string> validate(const ParameterSpecs& specs, const ParameterSet& set);

// Typed reads with the spec's default; throw InputError for a malformed or out-of-range value.
double getDouble(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name);
int getInt(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name);
bool getBool(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name);
std::string getChoice(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name);

// The spec named `name` in `specs`, or nullptr. The pointer points into `specs`, so a temporary
// list (Planner::parameters() returns a new one each call) is refused at compile time: keep the
// list in a variable first.
const ParameterSpec* findSpec(const ParameterSpecs& specs, const std::string& name);
const ParameterSpec* findSpec(ParameterSpecs&& specs, const std::string& name) = delete;

}  // namespace bd
