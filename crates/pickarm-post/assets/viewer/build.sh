#!/bin/sh
# Rebuild viewer.bundle.js (committed; the Rust build include_str!s it and never runs npm).
#   cd crates/pickarm-post/assets/viewer && npm ci && sh build.sh
set -eu
cd "$(dirname "$0")"
if [ ! -x node_modules/.bin/esbuild ]; then
  echo "build.sh: node_modules missing; run 'npm ci' here first" >&2
  exit 1
fi
THREE_VERSION=$(node -p "require('./node_modules/three/package.json').version")
node_modules/.bin/esbuild src/viewer.js \
  --bundle \
  --format=iife \
  --minify \
  --target=es2020 \
  --legal-comments=none \
  --define:process.env.NODE_ENV='"production"' \
  "--banner:js=/*! pickarm viewer | three.js ${THREE_VERSION} (c) 2010-2026 three.js authors, MIT licence: see LICENSE-three.txt */" \
  --outfile=viewer.bundle.js
# The bundle is inlined in a <script> element: it must not close it.
if grep -qi '</script' viewer.bundle.js; then
  echo "build.sh: viewer.bundle.js contains '</script'" >&2
  exit 1
fi
wc -c viewer.bundle.js
