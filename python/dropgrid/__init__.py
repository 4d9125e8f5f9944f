"""dropgrid: airdrop impact of lumped-mass grid structures on crushable cushions.

A thin Python layer over dropgrid's C++ library, for scripts and notebooks::

    import dropgrid
    model = dropgrid.read_model("examples/m37/m37.yaml")
    model.set("drop.height", 24.0)
    result = dropgrid.run(model)
    result.history["a_1"].max() / result.summary["gravity"]   # peak acceleration of node 1 in g

Models are read and checked by the same reader as model files (the contract of
docs/model-format.md); a bad model raises :class:`ModelError` naming the file, line and key.
Runs release the GIL, so a thread pool runs drops in parallel; Ctrl-C stops a run with
``KeyboardInterrupt``.
"""

from __future__ import annotations

import copy
import json
import re
from typing import Any, Dict, List, Optional

from . import _dropgrid
from ._dropgrid import ModelError

__all__ = ["Design", "Model", "ModelError", "Modes", "Result", "design", "modes", "read_model", "run"]

ModelError.__doc__ = """A model that does not follow the contract: one line "FILE:LINE:COLUMN: KEY: what is wrong".

Attributes: ``file``, ``line``, ``column`` (None when unknown), ``key`` (the key path, such as
``"members[3].nodes"``, or None) and ``problem`` (what is wrong, without the place)."""

_PATH_TOKEN = re.compile(r"\[(\d+)\]|\.?([^.\[\]]+)")


def _path_tokens(path: str) -> List[Any]:
    """'cushions[0].force' -> ['cushions', 0, 'force'] (names as text, list indices as int)."""
    tokens: List[Any] = []
    pos = 0
    while pos < len(path):
        m = _PATH_TOKEN.match(path, pos)
        if not m or m.end() == pos:
            raise ValueError(f"{path!r} is not a key path (names joined by '.', list items as [i])")
        tokens.append(int(m.group(1)) if m.group(1) is not None else m.group(2))
        pos = m.end()
    if not tokens:
        raise ValueError("an empty key path")
    return tokens


def _step(container: Any, token: Any, path: str, create: bool) -> Any:
    if isinstance(token, int):
        if not isinstance(container, list) or token >= len(container):
            raise KeyError(f"{path}: no item [{token}]")
        return container[token]
    if not isinstance(container, dict):
        raise KeyError(f"{path}: {token!r} is below a value, not a map")
    for key in (token, int(token) if token.isdigit() else None):  # node ids are integer keys
        if key is not None and key in container:
            return container[key]
    if create:
        container[token] = {}
        return container[token]
    raise KeyError(f"{path}: no key {token!r}")


def _set_path(data: Dict[str, Any], path: str, value: Any) -> None:
    tokens = _path_tokens(path)
    node: Any = data
    for token in tokens[:-1]:
        node = _step(node, token, path, create=True)
    last = tokens[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise KeyError(f"{path}: no item [{last}]")
        node[last] = value
    elif isinstance(node, dict):
        if last.isdigit() and int(last) in node:
            node[int(last)] = value
        else:
            node[last] = value
    else:
        raise KeyError(f"{path}: {last!r} is below a value, not a map")


class Model:
    """A checked model: the data as the user gave it (``to_dict()``) and the model dropgrid built
    from it. Every change goes through the reader again, so a model is always valid; a change
    that would make it invalid raises :class:`ModelError` and leaves the model as it was."""

    def __init__(self, native: Any, data: Dict[str, Any], source: str):
        self._native = native
        self._data = data
        self._source = source

    @classmethod
    def from_dict(cls, data: Dict[str, Any], name: str = "<dict>") -> "Model":
        """A model from a dict of the model file's structure (what ``yaml.safe_load`` or
        ``json.load`` of a model file gives). Raises ModelError as a file would (``.key`` names
        the entry; ``.file`` is ``name``)."""
        try:
            text = json.dumps(data, indent=1, allow_nan=True)
        except (TypeError, ValueError) as e:
            raise ModelError(f"{name}: not a model's data: {e}") from None
        try:
            native = _dropgrid.read_text(text, name)
        except ModelError as e:  # the JSON text's lines mean nothing to the caller: the key does
            place = f"{name}: {e.key}: " if e.key else f"{name}: "
            err = ModelError(place + e.problem)
            err.file, err.line, err.column, err.key, err.problem = name, None, None, e.key, e.problem
            raise err from None
        return cls(native, copy.deepcopy(data), name)

    def to_dict(self) -> Dict[str, Any]:
        """A deep copy of the model's data, as a model file would hold it."""
        return copy.deepcopy(self._data)

    def write(self, path: str) -> None:
        """Writes the model as a model file (YAML; sections as rigidities EI, GJ), atomically."""
        self._native.write(str(path))

    def yaml(self) -> str:
        """The model file's text that write() writes."""
        return self._native.yaml()

    @property
    def name(self) -> str:
        """The model's name (its ``name`` key; empty when it has none)."""
        return self._native.name

    @property
    def units(self) -> str:
        """'ips' (in, lbf, s) or 'si' (m, N, s)."""
        return self._native.units

    @property
    def gravity(self) -> float:
        """g in the model's units (386.09 in/s² or 9.80665 m/s² unless the file gives it)."""
        return self._native.gravity

    # --- editing: each change is checked by the reader, as a file would be ----------------------
    def _replace(self, data: Dict[str, Any]) -> None:
        checked = Model.from_dict(data, self._source)
        self._native, self._data = checked._native, checked._data

    def set(self, path: str, value: Any) -> None:
        """Sets the value at a key path (``"drop.velocity"``, ``"cushions[0].force"``,
        ``"materials.steel.E"``, ``"nodes.3"``), creating maps on the way where needed."""
        data = self.to_dict()
        _set_path(data, path, value)
        self._replace(data)

    def get(self, path: str) -> Any:
        """The value at a key path (a copy)."""
        node: Any = self._data
        for token in _path_tokens(path):
            node = _step(node, token, path, create=False)
        return copy.deepcopy(node)

    def _append(self, key: str, entry: Dict[str, Any]) -> None:
        data = self.to_dict()
        data.setdefault(key, []).append({k: v for k, v in entry.items() if v is not None})
        self._replace(data)

    def add_node(self, node_id: int, x: float, y: float) -> None:
        """A node at (x, y) in plan."""
        data = self.to_dict()
        data.setdefault("nodes", {})[int(node_id)] = [float(x), float(y)]
        self._replace(data)

    def add_member(self, a: int, b: int, section: str) -> None:
        """A member between nodes a and b, of a section of the model."""
        self._append("members", {"nodes": [int(a), int(b)], "section": section})

    def add_spring(self, a: int, b: int, k: float) -> None:
        """A vertical spring of stiffness k between nodes a and b."""
        self._append("springs", {"nodes": [int(a), int(b)], "k": float(k)})

    def add_damper(self, a: int, b: int, c: float) -> None:
        """A vertical dashpot of coefficient c between nodes a and b."""
        self._append("dampers", {"nodes": [int(a), int(b)], "c": float(c)})

    def add_mass(self, node: int, weight: Optional[float] = None, mass: Optional[float] = None,
                 Ix: Optional[float] = None, Iy: Optional[float] = None) -> None:
        """A lumped mass at a node: its weight (or mass) and rotary inertias."""
        self._append("masses", {"node": int(node), "weight": weight, "mass": mass, "Ix": Ix, "Iy": Iy})

    def add_pad(self, node: int, force: Optional[float] = None, material: Optional[str] = None,
                area: Optional[float] = None, thickness: Optional[float] = None, stroke: Optional[float] = None,
                gap: Optional[float] = None, law: Optional[str] = None) -> None:
        """A cushion pad under a node: a crush force, or a cushion material with area and thickness."""
        self._append("cushions", {"node": int(node), "force": force, "material": material, "area": area,
                                  "thickness": thickness, "stroke": stroke, "gap": gap, "law": law})

    def __repr__(self) -> str:
        return f"<dropgrid.Model {self.name or self._source!r}, {len(self._data.get('nodes', {}))} nodes>"


def read_model(path: str) -> Model:
    """Reads and checks a model file (YAML or JSON). Raises ModelError with its file, line and key."""
    native, data = _dropgrid.read_file(str(path))
    return Model(native, data, str(path))


_UNIT_OF_COLUMN = {"w": "length", "v": "length/s", "a": "length/s^2", "cushion_force": "force", "cushion_crush": "length"}
_UNITS = {"ips": {"length": "in", "force": "lbf"}, "si": {"length": "m", "force": "N"}}


class Result:
    """A run's results: ``history`` (numpy arrays by history.csv's column names, ``t`` first;
    views of one table, not copies), ``energy`` (the terms of the energy balance at every row, by
    energy.csv's column names), ``events`` (dicts t, node, from, to), ``summary`` (the dict
    summary.json holds) and ``units`` (each column's unit)."""

    def __init__(self, raw: Dict[str, Any]):
        self.columns: List[str] = list(raw["columns"])
        self.table = raw["table"]  # rows of t and the columns
        self.history: Dict[str, Any] = {"t": self.table[:, 0]}
        for i, c in enumerate(self.columns):
            self.history[c] = self.table[:, i + 1]
        self.events: List[Dict[str, Any]] = list(raw["events"])
        self.energy_table = raw["energy"]  # rows of t and the energy terms, as energy.csv
        self.energy: Dict[str, Any] = {"t": self.energy_table[:, 0]}
        for i, c in enumerate(raw["energy_columns"]):
            self.energy[c] = self.energy_table[:, i + 1]
        self._summary_text: str = raw["summary"]
        self.summary: Dict[str, Any] = json.loads(self._summary_text)
        names = _UNITS[self.summary["units"]]
        self.units: Dict[str, str] = {"t": "s"}
        for c in self.columns:
            kind = _UNIT_OF_COLUMN[c.rsplit("_", 1)[0]]
            self.units[c] = kind.replace("length", names["length"]).replace("force", names["force"])

    @property
    def t(self):
        """The history's times (s)."""
        return self.history["t"]

    @property
    def complete(self) -> bool:
        """Whether the run reached t_end (summary.json's ``complete``)."""
        return bool(self.summary["complete"])

    def peak_g(self, node: int) -> float:
        """The peak acceleration of an output node in g, as summary.json gives it."""
        return float(self.summary["nodes"][str(node)]["peak_accel_g"])

    def write(self, directory: str) -> None:
        """Writes history.csv, energy.csv, events.csv and summary.json into a folder, as ``dropgrid run`` does."""
        _dropgrid.write_result(str(directory), self.columns, self.table, self.energy_table, self.events, self._summary_text)

    def __repr__(self) -> str:
        state = "complete" if self.complete else "incomplete"
        return f"<dropgrid.Result {state}, {len(self.t)} rows x {len(self.columns)} columns, {len(self.events)} events>"


def run(model: Model, out: Optional[str] = None, integrator: Optional[str] = None, progress: bool = False) -> Result:
    """Simulates the drop of ``model`` (its analysis block; ``integrator`` overrides it: auto,
    bdf, adams, erk, rk4 or exact). With ``out`` the result folder is written too. The GIL is released
    while it runs; Ctrl-C raises KeyboardInterrupt. ``progress`` prints the time reached on stderr."""
    result = Result(model._native.run(integrator, progress))
    if out is not None:
        result.write(out)
    return result


class Modes:
    """Natural frequencies of the free structure: ``frequencies_hz`` and ``omega2`` (ascending;
    rigid-body modes 0), ``shapes`` (one column per mode, one row per active DOF, M*-normalised),
    ``dofs`` (the (node id, 'w' | 'rx' | 'ry') of each row)."""

    def __init__(self, raw: Dict[str, Any]):
        self.frequencies_hz = raw["frequencies_hz"]
        self.omega2 = raw["omega2"]
        self.shapes = raw["shapes"]
        self.dofs = [tuple(d) for d in raw["dofs"]]
        self.rigid_modes: int = raw["rigid_modes"]
        self.method: str = raw["method"]

    def __repr__(self) -> str:
        return f"<dropgrid.Modes {len(self.frequencies_hz)} modes, {self.rigid_modes} rigid, {self.method}>"


def modes(model: Model, n: int = 12, method: str = "auto") -> Modes:
    """The lowest ``n`` natural frequencies and mode shapes (as ``dropgrid modes``)."""
    return Modes(model._native.modes(int(n), method))


class Design:
    """Honeycomb stacks sized for a deceleration and proved by runs (as ``dropgrid design``):
    ``met`` and, where not, ``unmet`` (what fails, by how much); ``pads`` (one dict per stack:
    node, area, thickness, layers, force, tributary_weight, stroke, stroke_used, bottomed);
    ``runs`` (scale, mean_g, peak_g, peak_node, bottomed, min_margin, steps, wall_time_s);
    ``model``, the model with the stacks."""

    def __init__(self, raw: Dict[str, Any]):
        self.met: bool = raw["met"]
        self.unmet: List[str] = list(raw["unmet"])
        self.pads: List[Dict[str, Any]] = list(raw["pads"])
        self.runs: List[Dict[str, Any]] = list(raw["runs"])
        self.rule: str = raw["rule"]
        native, data = _dropgrid.read_text_with_data(raw["model_yaml"], "<design>")
        self.model = Model(native, data, "<design>")

    def __repr__(self) -> str:
        state = "met" if self.met else "not met"
        return f"<dropgrid.Design {state}, {len(self.pads)} stacks, {len(self.runs)} runs, {self.rule} rule>"


def design(model: Model, g: float, material: Optional[str] = None, stacks: Any = None, band: float = 0.05,
           max_thickness: Optional[float] = None, rule: str = "tributary") -> Design:
    """Sizes honeycomb stacks so that the main masses of ``model`` peak at no more than ``g`` and no
    less than (1 - band) g, as ``dropgrid design`` does. ``material``: a cushion material of the
    model (default its only one); ``stacks``: ``None`` (the model's pads, or 'auto' without any),
    ``'auto'``, ``'given'`` or a list of node ids; ``rule``: 'tributary' or 'stiffness'. The GIL is
    released while it runs."""
    return Design(model._native.design(float(g), material, stacks, float(band), max_thickness, rule))
