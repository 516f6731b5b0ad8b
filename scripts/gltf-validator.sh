#!/usr/bin/env bash
# The Khronos glTF Validator from npm (gltf-validator), outside the source
# tree, for the tests (test_cli_gltf: it checks what convert writes as .glb
# and .gltf). Installs the pinned version if it is not there yet, then prints
# the folder that holds node_modules/gltf-validator.
set -euo pipefail
version=2.0.0-dev.3.10
validator_dir=${SKELETON_GLTF_VALIDATOR_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/skeleton-gltf-validator}
if ! grep -qs "\"version\": \"$version\"" "$validator_dir/node_modules/gltf-validator/package.json"; then
    echo "== installing gltf-validator $version from npm into $validator_dir" >&2
    npm install --prefix "$validator_dir" --no-audit --no-fund --silent "gltf-validator@$version" >&2
fi
echo "$validator_dir"
