#!/usr/bin/env bash
# Installs one npm package, at one pinned version, into a cache folder for a test that drives it.
# Usage: bash install_npm_package.sh DIR PACKAGE VERSION
#   Leaves DIR/node_modules/PACKAGE at VERSION; does nothing when it is already there. Nothing is
#   saved to a package.json or lockfile. Exits 1, saying why, when npm cannot install it.
# Used by the three.js check (three) and the handout page's browser test (playwright-core).
set -euo pipefail
usage="usage: install_npm_package.sh DIR PACKAGE VERSION"
dir=${1:?$usage}
package=${2:?$usage}
version=${3:?$usage}
# Absolute, so that node's require reads it as a file and not as a package name.
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
manifest=$dir/node_modules/$package/package.json

version_in_cache() {
  [ -f "$manifest" ] && node -e 'process.stdout.write(require(process.argv[1]).version)' "$manifest"
}

if [ "$(version_in_cache || true)" = "$version" ]; then
  echo "install_npm_package: $package $version is already in $dir"
  exit 0
fi
if ! npm install --no-save --no-audit --no-fund --loglevel=error --fetch-retries=1 --fetch-timeout=60000 \
       --prefix "$dir" "$package@$version"; then
  echo "install_npm_package: npm could not install $package@$version (is the npm registry reachable?)" >&2
  exit 1
fi
found=$(version_in_cache || true)
if [ "$found" != "$version" ]; then
  echo "install_npm_package: wanted $package $version in $dir, found '${found:-nothing}'" >&2
  exit 1
fi
echo "install_npm_package: $package $version installed into $dir"
