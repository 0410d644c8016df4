// SPDX-License-Identifier: MIT
// Setting (or removing) the map's geodetic datum: where its world frame lies on the Earth. One
// undo step; the map file keeps it (the ROS YAML's `datum` key).
#pragma once

#include "widgets/document/document_command.h"

#include <optional>

#include "planner/core/geo_datum.h"

namespace bd {

class MapDocument;

class SetDatum : public DocumentCommand {
 public:
  SetDatum(MapDocument* document, std::optional<GeoDatum> datum);
  void undo() override;
  void redo() override;

 private:
  MapDocument* m_document;
  std::optional<GeoDatum> m_old, m_new;
};

}  // namespace bd
