"""pdsim from Python: scenes, runs, fields, comparisons and studies (docs/python.md).

The names follow the command's (docs/scenes.md "Program"): a scene is loaded and
validated as `pdsim check` does, a Simulation runs it as `pdsim run` does (the
same numbers, bit for bit), compare() and run_study() are `pdsim compare` and
`pdsim study`, and errors are the command's, as InputError (exit 2) and
NumericalError (exit 3).
"""

import csv
import json
import os

from . import _pdsim
from ._pdsim import InputError, NumericalError, OutputError, Scene

__all__ = [
    "InputError",
    "NumericalError",
    "OutputError",
    "Scene",
    "Simulation",
    "compare",
    "load_plugins",
    "load_scene",
    "plugins",
    "run_study",
    "scene_from_string",
]

# The build's layout: build/python/pdsim/ holds this package, and the
# plugins are in build/lib/pdsim/plugins, as they are for build/bin/pdsim.
_BUNDLED_PLUGINS = os.path.normpath(
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "lib", "pdsim", "plugins")
)
# Then PDSIM_PLUGIN_PATH, as for the command.
_pdsim._load_plugins(_BUNDLED_PLUGINS, [])


def load_plugins(path):
    """Loads the plugin libraries of a directory (or one library file), as `--plugin-path` does."""
    if not os.path.exists(path):
        raise InputError(f"plugin path {path}: no such file or directory")
    _pdsim._load_plugins("", [os.fspath(path)])


def _toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string: the same escapes
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        return _toml_value(value.tolist())
    raise InputError(f"override value {value!r}: not a TOML value (bool, number, string or list)")


def _override_texts(overrides):
    """The command's --set KEY=VALUE / --unset KEY texts.

    A dict maps dotted keys to Python values (None removes the key, as
    --unset does); a list gives the command's own texts, "KEY=VALUE".
    """
    if overrides is None:
        return []
    if isinstance(overrides, str):
        raise TypeError('overrides: a dict {"key": value} or a list of "KEY=VALUE" texts, not one string')
    if isinstance(overrides, dict):
        texts = []
        for key, value in overrides.items():
            texts.append(f"--unset {key}" if value is None else f"{key}={_toml_value(value)}")
        return texts
    return [str(o) for o in overrides]


def load_scene(path, overrides=None):
    """Reads, overrides and validates a scene file; raises InputError with the command's messages."""
    return _pdsim._load_scene(os.fspath(path), _override_texts(overrides))


def scene_from_string(text, overrides=None, name="<string>"):
    """A scene from TOML text; `name` stands in for the file name in messages and outputs."""
    return _pdsim._scene_from_string(text, name, _override_texts(overrides))


def plugins():
    """What `pdsim plugins` lists: kind, name, library, description, and each plugin's schema."""
    return _pdsim._plugins()


class Fields:
    """A run's per-cell fields, by name: sim.fields["displacement"].

    Arrays are over the lattice cells (the padded grid, row-major); sim.points
    picks the material points in the frames' order.  Every field but damage is
    a view of the run's memory (no copy, owndata False): the state fields
    writable, the constant ones (position, volume, kind, grain,
    orientation_deg) read-only; damage, derived from the bond states, is a new
    array on each access.
    """

    def __init__(self, sim):
        self._sim = sim

    def __getitem__(self, name):
        return self._sim._field(name)

    def __contains__(self, name):
        return name in self._sim._field_names()

    def __iter__(self):
        return iter(self._sim._field_names())

    def keys(self):
        return list(self._sim._field_names())

    def __repr__(self):
        return f"<pdsim fields: {', '.join(self.keys())}>"


class Simulation:
    """The run of one scene, as `pdsim run` runs it, stepped from Python.

    out: a directory for the usual outputs (frames, summary.json, energy.csv...);
    None writes nothing.  threads: OpenMP threads (the results do not depend on
    them).  The set-up (lattice, bonds, corrections) is done here.
    """

    def __init__(self, scene, threads=1, out=None, overwrite=False, progress=False):
        if not isinstance(scene, Scene):
            raise TypeError("Simulation(scene): a pdsim.Scene, from load_scene() or scene_from_string()")
        self.scene = scene
        self._sim = _pdsim._Simulation(scene, int(threads), "" if out is None else os.fspath(out), overwrite, progress)
        self.fields = Fields(self._sim)

    def step(self, n=1, callback=None):
        """Runs n more time steps; the GIL is released meanwhile.

        At the scene's last step the run ends, as the command's does (the last
        frame, summary.json; done becomes True).

        callback(sim), when given, is called after each step (it may read fields
        and change loads). Ctrl-C raises KeyboardInterrupt at the end of the step
        under way; the run can go on afterwards.
        """
        if callback is None:
            self._sim.step(int(n))
            return
        for _ in range(int(n)):
            if self.done:
                break
            self._sim.step(1)
            callback(self)

    def run(self):
        """On to the scene's end: its steps, or a static solver's convergence; returns summary()."""
        self._sim.run()
        return self.summary()

    @property
    def done(self):
        """Whether the run has ended (its outputs and summary.json are written)."""
        return self._sim.done

    @property
    def current_step(self):
        """The steps completed; -1 for a static solver."""
        return self._sim.current_step

    @property
    def time(self):
        return self._sim.time

    @property
    def exit_code(self):
        """The command's exit code for this run once it is done (0, 4 not converged, 130 interrupted)."""
        return self._sim.exit_code

    @property
    def points(self):
        """Cell indices of the material points, in the order of the frames' points."""
        return self._sim.points

    @property
    def grid_shape(self):
        """(rows, columns) of the padded lattice: a field's cells reshape to it."""
        return self._sim.grid_shape

    @property
    def body_force(self):
        """The body force density (N/m^3) this script applies, (cells, 2), a view to write into.

        Added to the scene's tractions at every boundary-condition update. In a
        scene without tractions, touch it once before the first step() or run().
        """
        return self._sim._body_force()

    def set_boundary_velocity(self, name, velocity):
        """The prescribed velocity (m/s, [vx, vy]) of velocity boundary `name` from the next step on."""
        vx, vy = velocity
        self._sim.set_boundary_velocity(name, (float(vx), float(vy)))

    def summary(self):
        """A dict with the content of summary.json (so far, until the run is done)."""
        return json.loads(self._sim._summary_json())

    def write_frame(self):
        """A VTK frame of the current state into the output directory, added to the .pvd."""
        self._sim.write_frame()


def compare(scene, out=None, threads=1, overwrite=False, progress=False):
    """`pdsim compare`: the scene's static solution against its reference (default fem).

    Returns the content of compare.json as a dict; out: a directory for the usual
    outputs (compare.json, error.png, the reference's frames), None writes nothing.
    """
    if isinstance(scene, (str, os.PathLike)):
        scene = load_scene(scene)
    code, text, warnings = _pdsim._compare(scene, "" if out is None else os.fspath(out), int(threads), overwrite,
                                           not progress)
    if not text:
        # As the command: exit 4 (not converged; solver.allow_unconverged = true compares anyway) or an interrupt.
        raise RuntimeError(
            f"pdsim compare: nothing was compared (exit {code}): "
            + ("the PD solution did not converge" if code == 4 else "the run was interrupted")
        )
    report = json.loads(text)
    report["warnings"] = list(warnings)
    return report


def _number(text):
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def run_study(path, out=None, overrides=None, threads=1, resume=False, verbose=False):
    """`pdsim study`: every case of a study file; returns the rows of results.csv as dicts.

    Numbers come back as int or float, everything else as the text of the file.
    """
    code, directory = _pdsim._run_study(os.fspath(path), _override_texts(overrides),
                                        "" if out is None else os.fspath(out), int(threads), resume, verbose)
    with open(os.path.join(directory, "results.csv"), newline="") as f:
        rows = [{k: _number(v) for k, v in row.items()} for row in csv.DictReader(f)]
    return rows
