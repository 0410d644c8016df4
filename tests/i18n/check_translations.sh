#!/usr/bin/env bash
# The translations are complete and current (ctest Translations.CompleteAndCurrent):
#  1. no translations/*.ts holds an unfinished, obsolete or vanished entry;
#  2. translations/update-translations.sh, run into a temporary copy, finds no string the .ts files
#     lack (a new tr() the translators have not seen) and drops none (an entry whose string the
#     sources no longer hold).
# Usage: check_translations.sh SOURCE_DIR
set -euo pipefail
src="${1:?usage: check_translations.sh SOURCE_DIR}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
status=0
count() { grep -c '<message' "$1" || true; }
for ts in "$src"/translations/bulldozer-studio_*.ts; do
  name="$(basename "$ts")"
  if grep -q 'type="\(unfinished\|obsolete\|vanished\)"' "$ts"; then
    echo "$name: unfinished or obsolete entries:"
    grep -B3 'type="\(unfinished\|obsolete\|vanished\)"' "$ts" | grep '<source>' | head -20
    status=1
  fi
  cp "$ts" "$tmp/"
done
TS_DIR="$tmp" bash "$src/translations/update-translations.sh" -silent
for ts in "$src"/translations/bulldozer-studio_*.ts; do
  name="$(basename "$ts")"
  if grep -q 'type="unfinished"' "$tmp/$name"; then
    echo "$name: the sources hold strings it has no translation for" \
         "(run translations/update-translations.sh and translate them):"
    grep -B3 'type="unfinished"' "$tmp/$name" | grep '<source>' | head -20
    status=1
  fi
  if [ "$(count "$tmp/$name")" -ne "$(count "$ts")" ]; then
    echo "$name: $(count "$ts") messages, but the sources hold $(count "$tmp/$name"):" \
         "run translations/update-translations.sh"
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "translations complete: $(ls "$src"/translations/*.ts | wc -l) files"
exit "$status"
