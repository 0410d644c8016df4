// SPDX-License-Identifier: MIT
#include "widgets/document/set_datum.h"

#include <QCoreApplication>

#include "widgets/document/map_document.h"

namespace bd {

SetDatum::SetDatum(MapDocument* document, std::optional<GeoDatum> datum)
    : m_document(document), m_old(document->map().datum()), m_new(datum) {
  setTextFn([set = datum.has_value()] {
    return set ? QCoreApplication::translate("Undo Commands", "Set Geodetic Datum")
               : QCoreApplication::translate("Undo Commands", "Remove Geodetic Datum");
  });
}

void SetDatum::undo() {
  m_document->applyDatum(m_old);
}

void SetDatum::redo() {
  m_document->applyDatum(m_new);
}

}  // namespace bd
