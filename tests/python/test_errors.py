# Errors are the command's: InputError (a ValueError) for what `pdsim`
# exits 2 on, NumericalError for exit 3, each with the command's message.
import re

import pytest

import pdsim
from conftest import BAR_SCENE, pdsim_command


def test_a_bad_override_is_the_commands_input_error(source, tmp_path):
    scene = source / "share/scenes/quickstart.toml"
    code, _, err = pdsim_command("check", scene, "--set", "material.C11=-1", "--set", "lattice.spacin=1")
    assert code == 2
    with pytest.raises(pdsim.InputError) as e:
        pdsim.load_scene(scene, overrides=["material.C11=-1", "lattice.spacin=1"])
    assert isinstance(e.value, ValueError)
    assert len(e.value.messages) == 2
    # The command prints each message on a line, then how many there were.
    assert err == str(e.value) + "\n" + "pdsim: 2 errors\n"
    assert "unknown key 'lattice.spacin'" in str(e.value) and "material.C11" in e.value.messages[1]


def test_a_scene_text_error_names_its_line_and_column(tmp_path):
    text = BAR_SCENE.replace('poisson_ratio = 0.0', 'poisson_ratio = "zero"')
    path = tmp_path / "bar.toml"
    path.write_text(text)
    code, _, err = pdsim_command("check", path)
    assert code == 2
    with pytest.raises(pdsim.InputError) as e:
        pdsim.load_scene(path)
    assert err.strip() == str(e.value)
    line = text.splitlines().index('poisson_ratio = "zero"') + 1
    assert f"bar.toml:{line}:" in str(e.value) and "material.poisson_ratio" in str(e.value)
    with pytest.raises(pdsim.InputError) as s:
        pdsim.scene_from_string(text, name=str(path))
    assert str(s.value) == str(e.value)


def test_a_blow_up_is_the_commands_numerical_error(source, tmp_path):
    scene = source / "share/scenes/quickstart.toml"
    unstable = {"solver.steps": 200, "solver.dt": 1.0e-7, "solver.allow_unstable": True}
    args = ["run", scene, "--out", tmp_path / "cli", "--quiet"]
    for k, v in unstable.items():
        args += ["--set", f"{k}={str(v).lower()}"]
    code, _, err = pdsim_command(*args)
    assert code == 3
    sim = pdsim.Simulation(pdsim.load_scene(scene, overrides=unstable), out=tmp_path / "py")
    with pytest.raises(pdsim.NumericalError) as e:
        sim.run()
    assert err.strip() == "pdsim: " + str(e.value)
    assert "numerical failure at step" in str(e.value) and "at point" in str(e.value)
    assert sim.done and sim.summary()["status"] == "failed"


def test_misuse_raises_with_a_reason(source):
    sim = pdsim.Simulation(pdsim.scene_from_string(BAR_SCENE))
    with pytest.raises(pdsim.InputError, match="static solver"):
        sim.step(1)
    with pytest.raises(pdsim.InputError, match="no boundary named 'pull'"):
        sim.set_boundary_velocity("pull", [0, 1])
    with pytest.raises(pdsim.OutputError, match="no outputs"):
        sim.write_frame()
    with pytest.raises(TypeError):
        pdsim.Simulation("share/scenes/quickstart.toml")


def test_overrides_take_python_values_and_none_unsets(source):
    scene = source / "share/scenes/quickstart.toml"
    s = pdsim.load_scene(scene, overrides={"material.orientation_deg": 15, "scene.name": "a [b]", "damage": None})
    assert s.name == "a [b]" and "[damage]" not in s.text
    assert re.search(r"^orientation_deg = 15(\.0)?$", s.text, re.M)
    with pytest.raises(TypeError):
        pdsim.load_scene(scene, overrides="solver.steps=3")
    with pytest.raises(pdsim.InputError, match="not a TOML value"):
        pdsim.load_scene(scene, overrides={"solver.steps": object()})
