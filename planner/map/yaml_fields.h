// SPDX-License-Identifier: MIT
// Internal to planner/map: reading YAML fields with errors that name the file, line and field.
// Only .cpp files include this (yaml-cpp stays a private dependency of the planner library).
#pragma once

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "planner/core/geo_datum.h"
#include "planner/core/geometry.h"

namespace bd::yamlio {

// Reads and parses `path`; InputError when it cannot be opened, is not YAML, or is not a mapping.
YAML::Node loadMappingFile(const std::string& path);

// "<file>: line N: " for a node with a position, "<file>: " otherwise.
std::string where(const std::string& file, const YAML::Node& node);

std::string readString(const YAML::Node& node, const std::string& file, const std::string& field);
double readDouble(const YAML::Node& node, const std::string& file, const std::string& field);
// Accepts 0/1 and true/false (ROS writes `negate: 0`).
bool readBool(const YAML::Node& node, const std::string& file, const std::string& field);
// A sequence of exactly `arity` finite numbers.
std::vector<double> readNumbers(const YAML::Node& node, const std::string& file,
                                const std::string& field, std::size_t arity);
// `[x, y]`, or nothing when the key is absent or null.
std::optional<Point2> readOptionalPoint(const YAML::Node& map, const std::string& file,
                                        const std::string& field);
// `[LAT, LON, HEADING]` (degrees, checked by validatedDatum), or nothing when absent or null.
std::optional<GeoDatum> readOptionalDatum(const YAML::Node& map, const std::string& file,
                                          const std::string& field);

// Formats a double so that reading it back gives the same value.
std::string exact(double value);
// "[a, b, ...]" with exact numbers.
std::string numbersText(std::initializer_list<double> values);
// "[x, y]" with exact numbers.
std::string pointText(Point2 p);
// "[LAT, LON, HEADING]" with exact numbers.
std::string datumText(const GeoDatum& datum);

}  // namespace bd::yamlio
