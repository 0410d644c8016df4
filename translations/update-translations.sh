#!/usr/bin/env bash
# Regenerates every translations/*.ts from the tr() / translate() / QT_TRANSLATE_NOOP strings in
# widgets/ and app/studio/ (Qt 6's lupdate; /usr/bin/lupdate is Qt 5's). Obsolete entries are
# dropped (-no-obsolete). -I . lets lupdate read the headers, so the contexts are the classes' full
# names (bd::MainWindow), as tr() looks them up. The translation check (tests/i18n) runs the same
# command into a temporary copy: keep the two in step (it reads LUPDATE_SOURCES from here).
# Usage: translations/update-translations.sh [lupdate options, e.g. -silent]
set -euo pipefail
cd "$(dirname "$0")/.."
LUPDATE="${LUPDATE:-/usr/lib/qt6/bin/lupdate}"
LUPDATE_SOURCES=(widgets app/studio)
TS_DIR="${TS_DIR:-translations}"  # the check runs it on a temporary copy
for ts in "$TS_DIR"/bulldozer-studio_*.ts; do
  "$LUPDATE" -I . -no-obsolete -locations relative "$@" "${LUPDATE_SOURCES[@]}" -ts "$ts"
done
