#!/usr/bin/env bash
# Regenerates tests/golden/*.png from the current renderer. Afterwards, open
# every image and look at it before committing: a golden is only as right as
# the picture in it.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)" --target test_golden
SKELETON_UPDATE_GOLDENS=1 build/default/tests/render/test_golden --gtest_filter='DataModels/*:Motion/*:PictureGolden.*:Scenes/*:ScenePictureGolden.*'
git status --short tests/golden
