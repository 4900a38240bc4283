# Shared by the pytest files: the CLI's path (CTest passes ROTPROOF_CLI) and scipy's conventions.
import os

import pytest

# scipy's 24 sequences: uppercase intrinsic, lowercase extrinsic, as rotproof spells them too.
SCIPY_SEQUENCES = [s for seq in ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ")
                   for s in (seq, seq.lower())]


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ROTPROOF_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("ROTPROOF_CLI does not name the rotproof binary (CTest sets it)")
    return path
