#!/usr/bin/env bash
# Regenerates the real-library fixtures: rotproof's stress vectors decoded by three.js, scipy, Eigen and glm.
# Usage: bash generate.sh ROTPROOF OUTDIR
#   ROTPROOF is the rotproof CLI (it must have `vectors --stress`); OUTDIR receives one CSV per
#   library and convention plus index.csv (file, convention, angles, decoder), which says how
#   to validate each: `rotproof validate --convention CONVENTION --angles ANGLES FILE`, and
#   scipy-table-7decimals.csv (scipy_table.py: scipy's matrices printed with 7 decimals).
#   The committed fixtures are tests/validate/real_output/fixtures/.
# Prerequisites (installed when missing, with sudo when not root): node and npm, /usr/bin/python3
#   with python3-numpy and python3-scipy, g++, libeigen3-dev, libglm-dev. three.js is installed
#   at a pinned version into $THREE_PREFIX (default: a temporary folder) by
#   tests/npm/install_npm_package.sh.
# The same inputs and library versions give the same bytes on every run.
set -euo pipefail
rotproof=${1:?usage: generate.sh ROTPROOF OUTDIR}
outdir=${2:?usage: generate.sh ROTPROOF OUTDIR}
here=$(cd "$(dirname "$0")" && pwd)
three_version=0.187.0
tait_bryan=(XYZ YXZ XZY YZX ZYX ZXY)
proper_euler=(XZX XYX YXY YZY ZYZ ZXZ)

die() { echo "generate: $*" >&2; exit 1; }
[ -x "$rotproof" ] || die "$rotproof is not executable"
"$rotproof" vectors --help | grep -q -- --stress || die "$rotproof has no 'vectors --stress'"

# Debian packages: install what is missing.
missing=()
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
command -v g++ >/dev/null || missing+=(g++)
[ -x /usr/bin/python3 ] || missing+=(python3)
/usr/bin/python3 -c 'import numpy' 2>/dev/null || missing+=(python3-numpy)
/usr/bin/python3 -c 'import scipy.spatial.transform' 2>/dev/null || missing+=(python3-scipy)
[ -f /usr/include/eigen3/Eigen/Geometry ] || missing+=(libeigen3-dev)
[ -f /usr/include/glm/gtx/euler_angles.hpp ] || missing+=(libglm-dev)
if [ ${#missing[@]} -gt 0 ]; then
  echo "generate: installing ${missing[*]}" >&2
  sudo=; [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get install -y "${missing[@]}" >&2 || die "apt-get install ${missing[*]} failed"
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
three_prefix=${THREE_PREFIX:-$tmp/three}
bash "$here/../../npm/install_npm_package.sh" "$three_prefix" three "$three_version" >&2
# No -march and no FP contraction: the decoders do exactly the operations the libraries write.
cxx=(g++ -std=c++17 -O2 -ffp-contract=off -Wall -Wextra)
"${cxx[@]}" -I/usr/include/eigen3 -o "$tmp/eigen_decode" "$here/eigen_decode.cpp"
"${cxx[@]}" -o "$tmp/glm_decode" "$here/glm_decode.cpp"

scipy_version=$(/usr/bin/python3 -c 'import scipy; print(scipy.__version__)')
eigen_version=$(printf '#include <Eigen/Core>\nEIGEN_WORLD_VERSION.EIGEN_MAJOR_VERSION.EIGEN_MINOR_VERSION\n' |
  g++ -E -P -I/usr/include/eigen3 -x c++ - | tail -n 1 | tr -d ' ')
glm_version=$(printf '#include <glm/detail/setup.hpp>\nGLM_VERSION_MAJOR.GLM_VERSION_MINOR.GLM_VERSION_PATCH.GLM_VERSION_REVISION\n' | g++ -E -P -x c++ - | tail -n 1 | tr -d ' ')

# The inputs: stress vectors of every convention, and the step-45 grid for scipy's pole rows.
for seq in "${tait_bryan[@]}" "${proper_euler[@]}"; do
  for frame in intrinsic extrinsic; do
    "$rotproof" vectors --stress --convention "$frame-$seq" -o "$tmp/stress-$frame-$seq.csv"
    "$rotproof" vectors --step 45 --convention "$frame-$seq" -o "$tmp/grid45-$frame-$seq.csv"
  done
done

out=$tmp/out
mkdir -p "$out"
index=$out/index.csv
echo "file,convention,angles,decoder" >"$index"

for order in "${tait_bryan[@]}"; do
  node "$here/threejs_decode.mjs" "$three_prefix" "$order" <"$tmp/stress-intrinsic-$order.csv" >"$out/threejs-$order.csv"
  echo "threejs-$order.csv,intrinsic-$order,rad,three $three_version Euler.setFromRotationMatrix $order" >>"$index"
done
for seq in "${tait_bryan[@]}" "${proper_euler[@]}"; do
  for frame in intrinsic extrinsic; do
    spelling=$seq; [ "$frame" = extrinsic ] && spelling=$(echo "$seq" | tr XYZ xyz)
    /usr/bin/python3 "$here/scipy_decode.py" "$spelling" "$tmp/stress-$frame-$seq.csv" "$tmp/grid45-$frame-$seq.csv" \
      >"$out/scipy-$frame-$seq.csv"
    echo "scipy-$frame-$seq.csv,$frame-$seq,deg,scipy $scipy_version Rotation.as_euler $spelling" >>"$index"
  done
done
# Not in index.csv: check_fixtures.py checks it on its own (rounded output, not a decoder's).
/usr/bin/python3 "$here/scipy_table.py" "$out/scipy-table-7decimals.csv"
for seq in "${tait_bryan[@]}" "${proper_euler[@]}"; do
  "$tmp/eigen_decode" "$seq" <"$tmp/stress-intrinsic-$seq.csv" >"$out/eigen-$seq.csv"
  echo "eigen-$seq.csv,intrinsic-$seq,rad,Eigen $eigen_version eulerAngles $seq" >>"$index"
done
for seq in "${tait_bryan[@]}" "${proper_euler[@]}"; do
  "$tmp/glm_decode" "$seq" <"$tmp/stress-intrinsic-$seq.csv" >"$out/glm-$seq.csv"
  echo "glm-$seq.csv,intrinsic-$seq,rad,glm $glm_version extractEulerAngle$seq" >>"$index"
done

mkdir -p "$outdir"
cp "$out"/*.csv "$outdir"/
echo "generate: $(($(wc -l <"$index") - 1)) fixtures, index.csv and scipy-table-7decimals.csv written to $outdir" >&2
