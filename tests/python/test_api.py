# The package's surface: conventions, vectors, table and detect as numpy arrays and exact strings.
import numpy as np
import pytest

import rotproof


def test_conventions_are_the_clis_24():
    conventions = rotproof.conventions()
    assert len(conventions) == 24
    assert len({c.id for c in conventions}) == 24
    assert [c.id for c in conventions[:2]] == ["intrinsic-XYZ", "extrinsic-XYZ"]
    hab = rotproof.find_convention("heading-attitude-bank")
    assert (hab.id, hab.sequence, hab.frame, hab.angles) == ("intrinsic-YZX", "YZX", "intrinsic",
                                                             ("heading", "attitude", "bank"))
    # every CLI spelling goes through the C++ lookup: scipy's, transforms3d's, aerospace digits
    assert rotproof.find_convention("YZX").id == "intrinsic-YZX"
    assert rotproof.find_convention("yzx").id == "extrinsic-YZX"
    assert rotproof.find_convention("3-2-1").id == rotproof.find_convention("ZYX").id
    assert rotproof.find_convention("sxyz").frame == "extrinsic"
    assert rotproof.find_convention("YZX", passive=True).passive
    with pytest.raises(ValueError, match="nonsense"):
        rotproof.find_convention("nonsense")


def test_vectors_arrays_and_exact_strings():
    v = rotproof.vectors("YZX")
    assert len(v) == 64
    assert v.angles.shape == (64, 3) and v.matrix.shape == (64, 3, 3) and v.quaternion.shape == (64, 4)
    assert v.axis_angle.shape == (64, 4) and v.exact.all() and v.family == ["grid"] * 64
    assert v.matrix.dtype == np.float64
    # each matrix a rotation, each quaternion unit with the canonical sign
    assert np.allclose(np.einsum("nki,nkj->nij", v.matrix, v.matrix), np.eye(3), atol=1e-15)
    assert np.allclose(np.linalg.norm(v.quaternion, axis=1), 1)
    assert v.matrix_exact[0] == (("1", "0", "0"), ("0", "1", "0"), ("0", "0", "1"))
    assert all(e in ("0", "1", "-1") for m in v.matrix_exact for row in m for e in row)
    s = rotproof.vectors("YZX", step=45, random=10, seed=3, stress=True)
    assert len(s) > 512 + 10 and "pole" in s.family and "random" in s.family
    assert not s.exact[s.family.index("random")]
    assert s.matrix_exact[s.family.index("random")] is None
    assert any("sqrt(2)/2" in row for m in s.matrix_exact if m for row in m)
    # the same seed gives the same rows
    assert np.array_equal(rotproof.vectors("ZYX", random=5, seed=9).angles,
                          rotproof.vectors("ZYX", random=5, seed=9).angles)
    xyzw = rotproof.vectors("YZX", scalar_first=False)
    assert np.array_equal(xyzw.quaternion[:, 3], v.quaternion[:, 0])


def test_vectors_bad_arguments():
    with pytest.raises(ValueError, match="step"):
        rotproof.vectors("YZX", step=7)
    with pytest.raises(ValueError, match="random"):
        rotproof.vectors("YZX", random=-1)
    with pytest.raises(ValueError):
        rotproof.vectors("XYZW")


def test_table_exact_strings_sympy_parses():
    t = rotproof.table()
    assert len(t) == 24 and t.convention == "intrinsic-YZX" and t.step == 90 and t.combinations == 64
    assert t.orientations[3].quaternion == ("sqrt(2)/2", "0", "-sqrt(2)/2", "0")
    assert len(t.composition) == 24 and len(t.classes) > 0 and t.orientations[0].class_name
    sympy = pytest.importorskip("sympy")
    for o in t.orientations:
        m = sympy.Matrix([[sympy.sympify(e) for e in row] for row in o.matrix])
        assert sympy.simplify(m.T * m - sympy.eye(3)) == sympy.zeros(3, 3)
    fine = rotproof.table("ZYX", step=45)
    assert fine.step == 45 and len(fine) > 24 and fine.composition == ()
    assert any("sqrt(2)" in e for o in fine.orientations for row in o.matrix for e in row)
    assert rotproof.table("YZX", passive=True).passive


def test_table_matches_the_cli_json(cli):
    import json
    import subprocess
    doc = json.loads(subprocess.run([cli, "table", "--convention", "ZXZ", "--step", "45", "--format", "json"],
                                    check=True, capture_output=True, text=True).stdout)
    t = rotproof.table("ZXZ", step=45)
    assert len(doc["orientations"]) == len(t)
    for o, j in zip(t.orientations, doc["orientations"]):
        assert o.matrix == tuple(tuple(r) for r in j["matrix"])
        assert o.quaternion == tuple(j["quaternion"][k] for k in "wxyz")
        assert o.axis == tuple(j["axis"]) and o.angle == j["angle"] and o.singular == j["singular"]


def test_detect_names_the_convention():
    v = rotproof.vectors("ZXY", random=50)
    fits = rotproof.detect(v.angles, v.matrix)
    assert [(f.convention, f.passive, f.degrees) for f in fits] == [("intrinsic-ZXY", False, True)]
    passive = rotproof.detect(np.radians(v.angles), v.matrix.transpose(0, 2, 1), tolerance=1e-9)
    assert [(f.convention, f.passive, f.degrees) for f in passive] == [("intrinsic-ZXY", True, False)]
    assert rotproof.detect(v.angles, quaternion=v.quaternion)[0].convention == "intrinsic-ZXY"
    xyzw = v.quaternion[:, [1, 2, 3, 0]]
    assert rotproof.detect(v.angles, quaternion=xyzw, scalar_first=False)[0].convention == "intrinsic-ZXY"
    with pytest.raises(ValueError, match="matrix or a quaternion"):
        rotproof.detect(v.angles)
