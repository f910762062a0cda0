"""The Python package's tests: run by ctest with PYTHONPATH at build/python and
CATSIM_BUILD_DIR / CATSIM_SOURCE_DIR set (tests/CMakeLists.txt)."""
import os
import pathlib
import subprocess

import pytest

BUILD = pathlib.Path(os.environ.get("CATSIM_BUILD_DIR", pathlib.Path(__file__).resolve().parents[2] / "build"))
SOURCE = pathlib.Path(os.environ.get("CATSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CONFIGS = SOURCE / "configs"
EXAMPLES = SOURCE / "sdk" / "examples" / "python"


def no_shared_memory_left():
    """no broker state in /dev/shm or /tmp (as the C++ tests check)"""
    if os.path.exists("/dev/shm/iceoryx_mgmt") or os.path.exists("/tmp/catsim-host.doorbell"):
        return False
    return not any(p.name.startswith("roudi") for p in pathlib.Path("/tmp").iterdir())


def host(*args, cwd=None, timeout=300):
    """catsim-host with argv (never a shell); (exit code, stdout, stderr)"""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(BUILD / "python")
    r = subprocess.run([str(BUILD / "bin" / "catsim-host"), *map(str, args)], capture_output=True, text=True,
                       cwd=cwd, env=env, timeout=timeout)
    return r.returncode, r.stdout, r.stderr


def error_lines(stderr):
    return [l for l in stderr.splitlines() if "error" in l.lower()]


@pytest.fixture
def tmp(tmp_path):
    return tmp_path
