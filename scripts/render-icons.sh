#!/usr/bin/env bash
# Renders the application icon resources/icons/bulldozer-studio.svg to the PNG sizes desktop
# environments use (resources/icons/hicolor/<N>x<N>/apps/bulldozer-studio.png, committed; the build
# embeds them and `cmake --install` installs them). Run after editing the SVG. Needs rsvg-convert
# (librsvg2-bin).
set -euo pipefail
cd "$(dirname "$0")/../resources/icons"
for size in 16 24 32 48 64 128 256; do
  mkdir -p "hicolor/${size}x${size}/apps"
  rsvg-convert -w "$size" -h "$size" bulldozer-studio.svg -o "hicolor/${size}x${size}/apps/bulldozer-studio.png"
done
