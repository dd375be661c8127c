#!/usr/bin/env bash
# Rebuild src/gesticulate/web/static/vendor/three.js: the parts of three.js (MIT, its LICENSE beside it) that the
# live page uses, one minified ES module, so that the page loads nothing from another site.
set -euo pipefail
cd "$(dirname "$0")/.."
version=0.187.0
vendor=src/gesticulate/web/static/vendor
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/entry.js" <<'JS'
export { Color, DirectionalLight, HemisphereLight, PerspectiveCamera, Scene, SRGBColorSpace, WebGLRenderer } from "three";
export { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";
JS
(cd "$work" && npm init -y >/dev/null && npm install --silent --no-audit --no-fund "three@$version" esbuild@0.25.9)
"$work/node_modules/.bin/esbuild" "$work/entry.js" --bundle --format=esm --minify --legal-comments=inline \
    --outfile="$vendor/three.js"
cp "$work/node_modules/three/LICENSE" "$vendor/three.LICENSE"
