# pdsim.compare and pdsim.run_study: the commands' comparison and study, their
# files' content as Python values.
import json

import pytest

import pdsim
from conftest import BAR_SCENE, pdsim_command

COARSE = {"lattice.spacing": 4.0e-7, "lattice.horizon_factor": 3.0, "solver.type": "cg_static"}


def test_compare_returns_compare_json(source, tmp_path):
    scene_file = source / "share/scenes/paper/s41_fe_single_static.toml"
    args = ["compare", scene_file, "--out", tmp_path / "cli", "--quiet"]
    for k, v in COARSE.items():
        args += ["--set", f"{k}={v}"]
    code, _, err = pdsim_command(*args)
    assert code == 0, err
    report = pdsim.compare(pdsim.load_scene(scene_file, overrides=COARSE), out=tmp_path / "py")
    cli = json.loads((tmp_path / "cli" / "compare.json").read_text())
    assert json.loads((tmp_path / "py" / "compare.json").read_text()) == {k: v for k, v in report.items() if k != "warnings"}
    assert report["field_rel_l2"] == cli["field_rel_l2"]  # same numbers, bit for bit
    assert report["probes"] == cli["probes"]
    assert 0 < report["field_rel_l2"] < 0.2
    # Without out, nothing is written and the report is the same.
    again = pdsim.compare(pdsim.load_scene(scene_file, overrides=COARSE))
    assert again["field_rel_l2"] == report["field_rel_l2"]


def test_a_study_from_python_returns_its_results(tmp_path):
    (tmp_path / "bar.toml").write_text(BAR_SCENE)
    (tmp_path / "study.toml").write_text(
        """
[study]
name = "bar stiffness"
scene = "bar.toml"
mode = "run"
directory = "out/study"

[sweep]
"material.youngs_modulus" = [1.0e11, 2.0e11]
"""
    )
    rows = pdsim.run_study(tmp_path / "study.toml", out=tmp_path / "out")
    assert len(rows) == 2
    assert [r["material.youngs_modulus"] for r in rows] == [1.0e11, 2.0e11]
    assert all(r["status"] == "completed" for r in rows)
    assert (tmp_path / "out" / "results.csv").exists()
    with pytest.raises(pdsim.InputError):
        pdsim.run_study(tmp_path / "study.toml", overrides=["sweep.nothing=[1]"], out=tmp_path / "bad")


def test_plugins_lists_what_the_command_lists():
    code, out, _ = pdsim_command("plugins")
    assert code == 0
    listed = pdsim.plugins()
    names = {(p["kind"], p["name"]) for p in listed}
    for line in out.splitlines()[1:]:
        kind, name = line.split()[:2]
        assert (kind, name) in names
    verlet = next(p for p in listed if p["name"] == "velocity_verlet")
    steps = next(k for k in verlet["schema"]["parameters"] if k["name"] == "steps")
    assert steps["type"] == "integer" and "number of time steps" in steps["doc"]
