# Loads set from Python: a uniform body force on a clamped bar, solved
# statically, against the closed form; a driven edge's velocity changed
# between steps.
import numpy as np
import pytest

import pdsim
from conftest import BAR_SCENE

E, L, B = 2.0e11, 2.0e-2, 1.0e9  # Young's modulus (Pa), bar length (m), body force density (N/m^3)


def bar_solution(b, spacing=1.0e-4):
    text = BAR_SCENE.replace("spacing = 1.0e-4", f"spacing = {spacing!r}")
    sim = pdsim.Simulation(pdsim.scene_from_string(text))
    force = sim.body_force
    assert force.shape == (len(sim.fields["kind"]), 2) and force.flags.owndata is False
    force[sim.points, 0] = b
    summary = sim.run()
    assert summary["converged"]
    x = sim.fields["position"][sim.points, 0]
    return x, sim.fields["displacement"][sim.points]


def closed_form(x, b):
    # Plane stress with nu = 0: sigma_xx = b (L - x), u_x = b / E (L x - x^2 / 2),
    # u_y = 0, with the clamp (three fictitious columns at u = 0) at x = 0.
    return b / E * (L * x - 0.5 * x * x)


def test_uniform_body_force_on_a_clamped_bar_matches_the_closed_form():
    # The PD force of a quadratic field is exact inside the body (its discrete
    # second moment is the one the material is calibrated to), so what is
    # left is the boundary layer, one horizon delta = 3 dx deep, at the clamp
    # and the free end: delta / L = 1.5 % bounds the error (measured: 0.60 %
    # of the tip displacement at dx = 1e-4 m, 0.30 % at 5e-5 m).
    errors = []
    for dx in (1.0e-4, 5.0e-5):
        x, u = bar_solution(B, dx)
        exact = closed_form(x, B)
        delta = 3.0 * dx
        errors.append(np.max(np.abs(u[:, 0] - exact)) / exact.max())
        assert errors[-1] <= delta / L
        assert u[:, 0].max() == pytest.approx(B * L * L / (2 * E), rel=delta / L)
        # No Poisson effect: lateral motion only from the surface layers (0.14 % measured).
        assert np.max(np.abs(u[:, 1])) <= delta / L * exact.max()
    # The boundary layer shrinks with the lattice: first order in dx (ratio 0.50 measured).
    assert 0.4 <= errors[1] / errors[0] <= 0.6


def test_the_solution_is_linear_in_the_body_force():
    _, u1 = bar_solution(B)
    _, u2 = bar_solution(-2 * B)
    assert np.allclose(u2, -2 * u1, rtol=1e-6, atol=1e-9 * np.abs(u1).max())


def test_changing_a_driven_edges_velocity_keeps_its_displacement_continuous(source):
    scene = pdsim.load_scene(source / "share/scenes/quickstart.toml", overrides={"solver.steps": 40})
    sim = pdsim.Simulation(scene)
    kind, y = sim.fields["kind"], sim.fields["position"][:, 1]
    top = (kind == 2) & (y > 0)
    u = sim.fields["displacement"]
    sim.step(20)
    held = u[top, 1].copy()
    assert held.max() > 0
    sim.set_boundary_velocity("top", [0.0, 0.0])
    sim.step(10)
    assert np.array_equal(u[top, 1], held)  # stopped where it was
    sim.set_boundary_velocity("top", [0.0, 1.0])
    t0 = sim.time
    sim.step(10)
    ramp = 1.0e-6  # the scene's ramp_time: D(t) = t^2 / (2 ramp) before it ends
    expected = held + 1.0 * (sim.time**2 - t0**2) / (2 * ramp)
    assert np.allclose(u[top, 1], expected, rtol=1e-12, atol=0)


def test_a_body_force_accelerates_the_body_by_b_over_rho(source):
    # No boundary at all: every point is free, and its first half step takes
    # v = dt/2 (f + b) / rho with f = 0 at rest.
    text = BAR_SCENE.replace('type = "cg_static"', 'type = "velocity_verlet"\nsteps = 1').replace(
        "tolerance = 1.0e-12\nmax_iterations = 20000", "")
    text = text[: text.index("[[boundary]]")] + text[text.index("[solver]"):]
    sim = pdsim.Simulation(pdsim.scene_from_string(text))
    sim.body_force[sim.points, 1] = 7.8e3  # 1 m/s^2 at rho = 7800
    sim.step(1)
    dt = sim.summary()["dt"]
    vy = sim.fields["velocity"][sim.points, 1]
    assert np.allclose(vy, dt * 1.0, rtol=1e-6)
