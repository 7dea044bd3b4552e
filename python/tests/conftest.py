import os
import pathlib
import shutil

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def mvpm_bin():
    """The `mvpm` binary the traces are compared with: $MVPM_BIN (set by
    .ci/run, which fails if it is missing) or the workspace's release build."""
    path = os.environ.get("MVPM_BIN")
    if path:
        assert pathlib.Path(path).is_file(), f"MVPM_BIN={path} does not exist"
        return path
    built = REPO / "target" / "release" / "mvpm"
    if built.is_file():
        return str(built)
    found = shutil.which("mvpm")
    if found is None:
        pytest.skip("no mvpm binary: build it with `cargo build --release -p runner` or set MVPM_BIN")
    return found


@pytest.fixture(scope="session")
def repo():
    return REPO
