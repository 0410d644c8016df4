// SPDX-License-Identifier: MIT
#include "planner/map/yaml_fields.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/core/input_error.h"

namespace bd::yamlio {

namespace {

[[noreturn]] void fail(const std::string& file, const YAML::Node& node, const std::string& field,
                       const std::string& what) {
  throw InputError(where(file, node) + field + ": " + what);
}

std::string scalarText(const YAML::Node& node) {
  return node.IsScalar() ? "'" + node.Scalar() + "'"
                         : "a " + std::string(node.IsSequence() ? "list" : "mapping");
}

// YAML forbids a key twice in one mapping, but yaml-cpp keeps both and a lookup finds the first:
// a second `resolution:` would be silently ignored. Refused here, in every nested mapping too.
void refuseDuplicateKeys(const YAML::Node& node, const std::string& path) {
  if (node.IsSequence()) {
    for (const auto& item : node)
      refuseDuplicateKeys(item, path);
    return;
  }
  if (!node.IsMap())
    return;
  std::map<std::string, int> seen;  // key -> line
  for (const auto& entry : node) {
    if (entry.first.IsScalar()) {
      const std::string& key = entry.first.Scalar();
      const int line = entry.first.Mark().line + 1;
      const auto [it, fresh] = seen.emplace(key, line);
      if (!fresh) {
        throw InputError(where(path, entry.first) + "duplicate key '" + key + "' (first on line " +
                         std::to_string(it->second) + ")");
      }
    }
    refuseDuplicateKeys(entry.second, path);
  }
}

// `arity` numbers, or nothing when the key is absent or null.
std::optional<std::vector<double>> readOptionalNumbers(const YAML::Node& node,
                                                       const std::string& file,
                                                       const std::string& field,
                                                       std::size_t arity) {
  if (!node.IsDefined() || node.IsNull())
    return std::nullopt;
  return readNumbers(node, file, field, arity);
}

}  // namespace

YAML::Node loadMappingFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path + ": cannot open file (" + std::strerror(errno) + ")");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw InputError(path + ": read error");
  YAML::Node root;
  try {
    root = YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": line " + std::to_string(e.mark.line + 1) + ": not valid YAML (" +
                     e.msg + ")");
  }
  if (!root.IsMap()) {
    throw InputError(path + ": expected a YAML mapping of keys to values, found " +
                     (root.IsNull() ? std::string("an empty file") : scalarText(root)));
  }
  refuseDuplicateKeys(root, path);
  return root;
}

std::string where(const std::string& file, const YAML::Node& node) {
  // A key absent from the file (e.g. a defaulted free_thresh) has no position, and Mark() on it
  // throws YAML::InvalidNode instead of the InputError the caller is building (found by fuzzing).
  if (!node.IsDefined())
    return file + ": ";
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0)
    return file + ": ";
  return file + ": line " + std::to_string(mark.line + 1) + ": ";
}

std::string readString(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node.IsDefined() || node.IsNull())
    throw InputError(file + ": missing field '" + field + "'");
  if (!node.IsScalar())
    fail(file, node, field, "expected text, found " + scalarText(node));
  return node.Scalar();
}

double readDouble(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node.IsDefined() || node.IsNull())
    throw InputError(file + ": missing field '" + field + "'");
  if (!node.IsScalar())
    fail(file, node, field, "expected a number, found " + scalarText(node));
  const std::string& text = node.Scalar();
  double value = 0.0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (!text.empty() && *begin == '+')
    ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
    fail(file, node, field, scalarText(node) + " is not a number");
  }
  return value;
}

bool readBool(const YAML::Node& node, const std::string& file, const std::string& field) {
  if (!node.IsDefined() || node.IsNull())
    throw InputError(file + ": missing field '" + field + "'");
  if (node.IsScalar()) {
    const std::string& t = node.Scalar();
    if (t == "0" || t == "false" || t == "False" || t == "FALSE")
      return false;
    if (t == "1" || t == "true" || t == "True" || t == "TRUE")
      return true;
  }
  fail(file, node, field, scalarText(node) + " is not 0, 1, true or false");
}

std::vector<double> readNumbers(const YAML::Node& node, const std::string& file,
                                const std::string& field, std::size_t arity) {
  if (!node.IsDefined() || node.IsNull())
    throw InputError(file + ": missing field '" + field + "'");
  if (!node.IsSequence() || node.size() != arity) {
    fail(file, node, field,
         "expected a list of " + std::to_string(arity) + " numbers, found " +
             (node.IsSequence() ? "a list of " + std::to_string(node.size()) : scalarText(node)));
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < arity; ++i) {
    values.push_back(readDouble(node[i], file, field + "[" + std::to_string(i) + "]"));
  }
  return values;
}

std::optional<Point2> readOptionalPoint(const YAML::Node& map, const std::string& file,
                                        const std::string& field) {
  const auto v = readOptionalNumbers(map[field], file, field, 2);
  return v ? std::optional<Point2>(Point2{(*v)[0], (*v)[1]}) : std::nullopt;
}

std::optional<GeoDatum> readOptionalDatum(const YAML::Node& map, const std::string& file,
                                          const std::string& field) {
  const YAML::Node node = map[field];
  const auto v = readOptionalNumbers(node, file, field, 3);
  if (!v)
    return std::nullopt;
  return validatedDatum(GeoDatum{(*v)[0], (*v)[1], (*v)[2]}, where(file, node) + field);
}

std::string exact(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)ec;
  return std::string(buffer, ptr);
}

std::string numbersText(std::initializer_list<double> values) {
  std::string text(1, '[');
  for (const double v : values) {
    if (text.size() > 1)
      text += ", ";
    text += exact(v);
  }
  text += ']';
  return text;
}

std::string pointText(Point2 p) {
  return numbersText({p.x, p.y});
}

std::string datumText(const GeoDatum& datum) {
  return numbersText({datum.latitude, datum.longitude, datum.heading});
}

}  // namespace bd::yamlio
