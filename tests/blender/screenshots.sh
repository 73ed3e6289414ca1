#!/usr/bin/env bash
# Blender.Screenshots: the add-on's screenshots (screenshots.py) made by Blender with its
# interface drawn on a virtual display (xvfb-run), into OUT (docs/images/blender refreshes the
# docs'; the gallery's --docs-check leaves that folder to this).
# Skipped (exit 77) without Blender or xvfb-run. Usage: screenshots.sh PYTHON_PACKAGE_DIR OUT
set -euo pipefail
for tool in blender xvfb-run; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "$tool is not installed (scripts/install-deps.sh installs it): skipped"
    exit 77
  fi
done
out=$2
mkdir -p "$out"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
rm -f "$out/screenshots.ok"
BLENDER_USER_SCRIPTS="$profile/scripts" BLENDER_USER_CONFIG="$profile/config" \
  DEPICT_PYTHONPATH="$1" \
  timeout 600 xvfb-run -a -s "-screen 0 1280x720x24" \
  blender --factory-startup --python "$(dirname "$0")/screenshots.py" -- "$out"
if [ ! -f "$out/screenshots.ok" ]; then
  echo "the screenshots did not all go through (see above)"
  exit 1
fi
rm -f "$out/screenshots.ok"
