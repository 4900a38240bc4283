#!/usr/bin/env bash
# Puts the npm package playwright-core, at one pinned version, into a cache folder for check_page.mjs.
# Usage: bash install_playwright.sh DIR VERSION
#   Afterwards DIR/node_modules/playwright-core is at VERSION (already there: nothing is done). No
#   package.json or lockfile is written. Exits 1 with a reason when npm cannot install it.
# playwright-core brings no browser: the test drives Debian's chromium (./run installs it).
set -euo pipefail
dir=${1:?usage: install_playwright.sh DIR VERSION}
version=${2:?usage: install_playwright.sh DIR VERSION}
manifest=$dir/node_modules/playwright-core/package.json

version_in_cache() {
  [ -f "$manifest" ] && node -e 'process.stdout.write(require(process.argv[1]).version)' "$manifest"
}

if [ "$(version_in_cache || true)" = "$version" ]; then
  echo "install_playwright: playwright-core $version is already in $dir"
  exit 0
fi
mkdir -p "$dir"
if ! npm install --no-save --no-audit --no-fund --loglevel=error --fetch-retries=1 --fetch-timeout=60000 \
       --prefix "$dir" "playwright-core@$version"; then
  echo "install_playwright: npm could not install playwright-core@$version (is the npm registry reachable?)" >&2
  exit 1
fi
found=$(version_in_cache || true)
if [ "$found" != "$version" ]; then
  echo "install_playwright: wanted playwright-core $version in $dir, found '${found:-nothing}'" >&2
  exit 1
fi
echo "install_playwright: playwright-core $version installed into $dir"
