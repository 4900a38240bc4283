#!/usr/bin/env bash
# The assumption check catches an axiom that is not the standard library's:
# assumptions_self_test.sh COQC.
set -euo pipefail
coqc=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/own.v" <<'COQ'
Require Import Reals.
Open Scope R_scope.
Axiom rotproof_own_axiom : forall x : R, x = 0.
Theorem uses_it : sin 1 = 0.
Proof. apply rotproof_own_axiom. Qed.
Print Assumptions uses_it.
COQ
(cd "$tmp" && "$coqc" -q own.v >coqc.out 2>&1)
if bash "$here/check_assumptions.sh" "$tmp/coqc.out"; then
  echo "FAIL: the assumption check accepted rotproof_own_axiom"; exit 1
fi
echo "the assumption check rejects an axiom of the file's own"
