#!/usr/bin/env bash
# check_assumptions.sh COQC_OUTPUT [BLOCKS]: every `Print Assumptions` block in coqc's output
# lists only axioms of Coq's standard library of real numbers (the allowlist below), and there
# are BLOCKS of them (default 1), one per Print Assumptions asked for.
set -euo pipefail
out=$1 expected=${2:-1}
# The axioms Coq 8.16's Reals rests on: the constructive reals' completeness and
# decidability of order, and functional extensionality used by the classical reals.
allowed='^(ClassicalDedekindReals\.sig_forall_dec|ClassicalDedekindReals\.sig_not_dec|FunctionalExtensionality\.functional_extensionality_dep|Classical_Prop\.classic|PropExtensionality\.propositional_extensionality|ConstructiveCauchyReals\.CRealLtEpsilon|Rdefinitions\.[A-Za-z_]+|Raxioms\.[A-Za-z_]+)$'
blocks=$(grep -c -E '^(Axioms:|Closed under the global context)' "$out" || true)
if [ "$blocks" -ne "$expected" ]; then
  echo "FAIL: $blocks Print Assumptions blocks, expected $expected"; cat "$out"; exit 1
fi
# Axiom names start a line inside an Axioms: block (their types follow, indented).
status=0
while IFS= read -r name; do
  if ! [[ $name =~ $allowed ]]; then
    echo "FAIL: assumption $name is not one of the standard library's real-number axioms"; status=1
  fi
done < <(awk '/^Axioms:/ {inside = 1; next} /^Closed under/ {inside = 0} inside && /^[A-Za-z_]/ {print $1}' "$out")
exit $status
