# Shared by the tests of the Python module (docs/python.md).  ctest runs them
# with PYTHONPATH=build/python, PDSIM_BINARY (the command, to compare with)
# and, from scripts/test.sh, PDSIM_SOURCE_DIR (a bare copy of the tracked files).
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("PDSIM_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("PDSIM_BINARY", str(SOURCE / "build" / "bin" / "pdsim"))


@pytest.fixture
def source():
    return SOURCE


def pdsim_command(*args, cwd=None):
    """Runs the pdsim command; returns (exit code, stdout, stderr)."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, env=env, cwd=cwd)
    return p.returncode, p.stdout, p.stderr


# A bar along x, clamped at its left end, with no Poisson effect (nu = 0):
# under a uniform body force b its plane-stress solution is the 1D one.
BAR_SCENE = """
[scene]
name = "bar under a uniform body force"
plane = "stress"
thickness = 1.0e-3

[lattice]
spacing = 1.0e-4
horizon_factor = 3.0

[body]
shape = "rectangle"
min = [0.0, 0.0]
max = [2.0e-2, 2.0e-3]

[material]
type = "osb_isotropic"
youngs_modulus = 2.0e11
poisson_ratio = 0.0
density = 7800.0
fracture_toughness = 5.0e7

[[boundary]]
name = "clamp"
type = "fixed"
side = "left"
layers = 3

[solver]
type = "cg_static"
tolerance = 1.0e-12
max_iterations = 20000

[output]
directory = "out/bar"
fields = ["displacement"]
"""
