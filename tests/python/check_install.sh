#!/usr/bin/env bash
# The installed package: `cmake --install` into a temporary prefix, then `import rotproof` there from
# a clean environment (no build tree on the path), and the default prefix's directory on sys.path.
# check_install.sh BUILD_DIR PYTHON INSTALL_PREFIX RELATIVE_DIR
set -euo pipefail
build_dir=$1 python=$2 prefix=$3 reldir=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build_dir" --prefix "$tmp/prefix" >"$tmp/install.log" ||
  { cat "$tmp/install.log"; fail "cmake --install"; }
site=$tmp/prefix/$reldir
for f in __init__.py _results.py testing.py; do
  [ -e "$site/rotproof/$f" ] || fail "rotproof/$f is not installed in $site"
done
ls "$site"/rotproof/_rotproof*.so >/dev/null 2>&1 || fail "the compiled module is not installed in $site/rotproof"
# From another directory, with nothing but the installed package on the path.
(cd "$tmp" && env -i PATH=/usr/bin:/bin PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 "$python" -c '
import rotproof, rotproof.testing, sys
assert rotproof.__file__.startswith(sys.argv[1]), rotproof.__file__
v = rotproof.vectors("YZX", random=10)
assert rotproof.validate(angles=v.angles, matrix=v.matrix, convention="YZX").ok
print("installed rotproof", rotproof.__version__, "imports from", rotproof.__file__)
' "$site") || fail "the installed package does not import or work"
# The configured prefix: when it is the interpreter's own (Debian: /usr/local), the package's
# directory there is on that interpreter's sys.path, so `import rotproof` needs no PYTHONPATH.
"$python" - "$prefix" "$reldir" <<'PY' || fail "the default install directory is not on sys.path"
import os, sys, sysconfig
prefix, reldir = sys.argv[1], sys.argv[2]
if os.path.normpath(sysconfig.get_path("data")) == os.path.normpath(prefix):
    target = os.path.normpath(os.path.join(prefix, reldir))
    assert target in map(os.path.normpath, sys.path), (target, sys.path)
    print("the default destination", target, "is on sys.path")
else:
    print("prefix", prefix, "is not the interpreter's own: PYTHONPATH=" + os.path.join(prefix, reldir))
PY
