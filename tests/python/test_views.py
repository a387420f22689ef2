# Fields are views of the run's own memory, and a view never dangles: it
# keeps the run alive.
import gc

import numpy as np
import pytest

import pdsim


@pytest.fixture
def sim(source):
    scene = pdsim.load_scene(source / "share/scenes/quickstart.toml", overrides={"solver.steps": 20})
    return pdsim.Simulation(scene)


def test_state_fields_are_views_without_copy(sim):
    for name in ("displacement", "velocity", "force", "dilatation"):
        a = sim.fields[name]
        assert a.flags.owndata is False and a.flags.writeable, name
        assert a.base is not None
    for name in ("position", "volume", "kind", "grain", "orientation_deg"):
        a = sim.fields[name]
        assert a.flags.owndata is False and not a.flags.writeable, name
        assert np.shares_memory(a, sim.fields[name]), name  # made once, then the same memory
    assert sim.fields["damage"].flags.owndata  # derived from the bonds on each access
    u = sim.fields["displacement"]
    sim.step(10)
    # The same memory: the view taken before the steps shows their result.
    assert np.array_equal(u, sim.fields["displacement"])
    assert np.abs(u).max() > 0.0
    assert np.shares_memory(u, sim.fields["displacement"])


def test_a_view_outlives_the_simulation_it_came_from(sim):
    sim.step(5)
    u = sim.fields["displacement"]
    v = sim.fields["velocity"]
    expected = u.copy(), v.copy()
    del sim
    gc.collect()
    # Still the run's memory, still readable, still its values.
    assert np.array_equal(u, expected[0])
    assert np.array_equal(v, expected[1])
    assert u.flags.owndata is False


def test_writing_into_a_view_changes_the_run(sim):
    points = sim.points
    sim.fields["velocity"][points[0]] = [1.0, 2.0]
    assert list(sim.fields["velocity"][points[0]]) == [1.0, 2.0]


def test_a_callback_runs_after_every_step(sim):
    seen = []
    sim.step(4, callback=lambda s: seen.append((s.current_step, s.fields["displacement"].max())))
    assert [step for step, _ in seen] == [1, 2, 3, 4]


def test_unknown_field_names_the_known_ones(sim):
    with pytest.raises(KeyError, match="fields: displacement"):
        sim.fields["strain"]
    assert "damage" in sim.fields and "velocity" in sim.fields.keys()
