#!/bin/sh
# Trunk post_build hook: stamp the service worker's cache name and asset list.
# Runs in Trunk's staging directory ($TRUNK_STAGING_DIR).
set -eu
dir="${TRUNK_STAGING_DIR:?}"
cd "$dir"
hash=$(find . -type f ! -name sw.js | sort | xargs cat | sha256sum | cut -c1-12)
stamp="$(date -u +%Y%m%d%H%M%S)-$hash"
assets=$(find . -type f ! -name sw.js | sed 's|^\./||' | sort | sed 's|.*|"./&"|' | paste -sd, -)
assets="\"./\",$assets"
sed -i "s|__BUILD_STAMP__|$stamp|; s|__ASSETS__|$assets|" sw.js
echo "sw.js cache downhole-$stamp"
