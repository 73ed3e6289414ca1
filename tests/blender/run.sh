#!/usr/bin/env bash
# Blender.Addon: the add-on's tests (test_addon.py) in Debian's Blender, background mode, a
# clean profile (factory settings, the add-on installed into a scripts folder of its own).
# Skipped (exit 77) where Blender is not installed. Usage: run.sh PYTHON_PACKAGE_DIR DEPICT_CLI OUT
set -euo pipefail
if ! command -v blender >/dev/null 2>&1; then
  echo "Blender is not installed (scripts/install-deps.sh installs Debian's): skipped"
  exit 77
fi
out=$3
rm -rf "$out"
mkdir -p "$out/scripts"
BLENDER_USER_SCRIPTS="$out/scripts" BLENDER_USER_CONFIG="$out/config" \
  DEPICT_PYTHONPATH="$1" DEPICT_CLI="$2" \
  blender -b --factory-startup --python-exit-code 1 \
  --python "$(dirname "$0")/test_addon.py" -- "$out"
