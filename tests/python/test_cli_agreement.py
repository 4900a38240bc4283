# The module and the CLI agree: scipy's as_euler on rotproof's stress vectors, checked by
# assert_matrix_to_euler and by `rotproof validate` on a CSV of the same rows (same failing rows,
# checks, causes and summary).
import csv
import json
import subprocess

import pytest
from scipy.spatial.transform import Rotation

import rotproof
from rotproof.testing import assert_matrix_to_euler


def cli_validate(cli, tmp_path, convention, angles, matrix, family, extra=()):
    conv = rotproof.find_convention(convention)
    path = tmp_path / "rows.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["family", *conv.angles] + [f"m{r}{c}" for r in range(3) for c in range(3)])
        for fam, a, m in zip(family, angles, matrix.reshape(-1, 9)):
            w.writerow([fam] + [repr(float(x)) for x in a] + [repr(float(x)) for x in m])
    run = subprocess.run([cli, "validate", str(path), "--convention", convention, "--format", "json", *extra],
                         capture_output=True, text=True)
    assert run.returncode in (0, 1), run.stderr
    return json.loads(run.stdout)


@pytest.mark.filterwarnings("ignore:Gimbal lock detected")  # scipy says so at the poles; the rows show it
@pytest.mark.parametrize("seq", ["YZX", "zyx", "ZXZ"])
def test_as_euler_same_verdicts_as_the_cli(cli, tmp_path, seq):
    decode = lambda m: Rotation.from_matrix(m).as_euler(seq, degrees=True)  # noqa: E731
    kwargs = dict(step=30, random=300, stress=True)
    try:
        result = assert_matrix_to_euler(decode, seq, **kwargs)
        message = None
    except AssertionError as e:
        message = str(e)
        result = None
    v = rotproof.vectors(seq, **kwargs)
    angles = decode(v.matrix)
    ours = rotproof.validate(angles=angles, matrix=v.matrix, family=v.family, convention=seq, keep=None)
    theirs = cli_validate(cli, tmp_path, seq, angles, v.matrix, v.family)
    # the driver and validate() on the same rows give the same verdict
    assert (message is None) == ours.ok
    if result is not None:
        assert result.summary.rows == ours.summary.rows
    # the CLI's lines are 1-based with the header at line 1: row i is line i + 2
    assert theirs["summary"]["rows"] == ours.summary.rows
    assert theirs["summary"]["failed"] == ours.summary.failed
    assert theirs["summary"]["passed"] == ours.summary.passed
    cli_failures = sorted((f["line"] - 2, f["check"], f["entry"], tuple(f["causes"])) for f in theirs["failures"])
    our_failures = sorted((f.index, f.check, f.entry, f.causes) for f in ours.failures)
    assert our_failures == cli_failures
    for f, g in zip(sorted(ours.failures, key=lambda f: (f.index, f.check)),
                    sorted(theirs["failures"], key=lambda f: (f["line"], f["check"]))):
        assert f.found == g["found"] and f.error == g["error"] and f.expected == g["expected"]
    cli_causes = {c["id"]: c["rows"] for c in theirs["causes"] if c["rows"]}
    assert {k: c.rows for k, c in ours.causes.items()} == cli_causes
    if message is not None:
        # the AssertionError tells the same causes the CLI does
        for c in theirs["causes"]:
            if c["rows"]:
                assert c["title"] in message or c["text"] in message, (c, message)
