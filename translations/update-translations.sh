#!/usr/bin/env bash
# Regenerates the .ts files from every tr() / translate() string in widgets/ and app/studio/
# (Qt 6's lupdate; /usr/bin/lupdate is Qt 5's). Obsolete entries are dropped. -I . lets lupdate read
# the headers, so the contexts are the classes' full names (bd::MainWindow), as tr() looks them up.
set -euo pipefail
cd "$(dirname "$0")/.."
/usr/lib/qt6/bin/lupdate -I . -no-obsolete -locations relative widgets app/studio -ts translations/bulldozer-studio_de.ts
