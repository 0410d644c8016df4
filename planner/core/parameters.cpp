// SPDX-License-Identifier: MIT
#include "planner/core/parameters.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "planner/core/input_error.h"

namespace bd {

std::optional<std::string> ParameterSet::raw(const std::string& name) const {
  auto it = m_values.find(name);
  if (it == m_values.end()) return std::nullopt;
  return it->second;
}

const ParameterSpec* findSpec(const ParameterSpecs& specs, const std::string& name) {
  for (const auto& s : specs)
    if (s.name == name) return &s;
  return nullptr;
}

namespace {

std::string formatNumber(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool parseDouble(const std::string& text, double& out) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, out);
  return ec == std::errc() && ptr == end && std::isfinite(out);
}

// Returns the problem with `value` for `spec`, or an empty string when it is fine.
std::string check(const ParameterSpec& spec, const std::string& value) {
  using T = ParameterSpec::Type;
  switch (spec.type) {
    case T::Bool:
      if (value == "true" || value == "false" || value == "1" || value == "0") return {};
      return spec.name + ": '" + value + "' is not true or false";
    case T::Choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), value) != spec.choices.end())
        return {};
      {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : "|") + c;
        return spec.name + ": '" + value + "' is not one of " + list;
      }
    case T::Int:
    case T::Double: {
      double v = 0;
      if (!parseDouble(value, v)) return spec.name + ": '" + value + "' is not a number";
      if (spec.type == T::Int && v != std::floor(v))
        return spec.name + ": '" + value + "' is not a whole number";
      if (v < spec.minimum)
        return spec.name + ": " + value + " is below the minimum " + formatNumber(spec.minimum);
      if (v > spec.maximum)
        return spec.name + ": " + value + " is above the maximum " + formatNumber(spec.maximum);
      return {};
    }
  }
  return {};
}

const ParameterSpec& requireSpec(const ParameterSpecs& specs, const std::string& name) {
  const ParameterSpec* spec = findSpec(specs, name);
  if (!spec) throw InputError("unknown parameter '" + name + "'");
  return *spec;
}

std::string valueOrDefault(const ParameterSpec& spec, const ParameterSet& set) {
  std::string value = set.raw(spec.name).value_or(spec.defaultValue);
  if (std::string problem = check(spec, value); !problem.empty()) throw InputError(problem);
  return value;
}

}  // namespace

std::optional<std::string> validate(const ParameterSpecs& specs, const ParameterSet& set) {
  for (const auto& [name, value] : set.values()) {
    const ParameterSpec* spec = findSpec(specs, name);
    if (!spec) return "unknown parameter '" + name + "'";
    if (std::string problem = check(*spec, value); !problem.empty()) return problem;
  }
  return std::nullopt;
}

double getDouble(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name) {
  double v = 0;
  parseDouble(valueOrDefault(requireSpec(specs, name), set), v);
  return v;
}

int getInt(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name) {
  return static_cast<int>(std::lround(getDouble(specs, set, name)));
}

bool getBool(const ParameterSpecs& specs, const ParameterSet& set, const std::string& name) {
  const std::string v = valueOrDefault(requireSpec(specs, name), set);
  return v == "true" || v == "1";
}

std::string getChoice(const ParameterSpecs& specs, const ParameterSet& set,
                      const std::string& name) {
  return valueOrDefault(requireSpec(specs, name), set);
}

}  // namespace bd
