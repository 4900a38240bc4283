#!/usr/bin/env bash
# Installs the npm package three, at one pinned version, into a cache folder for check_threejs.mjs.
# Usage: bash install_threejs.sh DIR VERSION
#   Leaves DIR/node_modules/three at VERSION; does nothing when it is already there. Nothing is
#   saved to a package.json or lockfile. Exits non-zero, saying why, when npm cannot install it.
set -euo pipefail
dir=${1:?usage: install_threejs.sh DIR VERSION}
version=${2:?usage: install_threejs.sh DIR VERSION}
manifest=$dir/node_modules/three/package.json

installed_version() {
  [ -f "$manifest" ] && node -e 'process.stdout.write(require(process.argv[1]).version)' "$manifest"
}

if [ "$(installed_version || true)" = "$version" ]; then
  echo "install_threejs: three $version already in $dir"
  exit 0
fi
mkdir -p "$dir"
if ! npm install --no-save --no-audit --no-fund --loglevel=error --fetch-retries=1 --fetch-timeout=60000 \
       --prefix "$dir" "three@$version"; then
  echo "install_threejs: npm install three@$version failed (is the npm registry reachable?)" >&2
  exit 1
fi
got=$(installed_version || true)
if [ "$got" != "$version" ]; then
  echo "install_threejs: expected three $version in $dir, found '${got:-nothing}'" >&2
  exit 1
fi
echo "install_threejs: three $version installed into $dir"
