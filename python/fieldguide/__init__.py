"""fieldguide: computational optimal control from Python.

Guess-free trajectory optimization (particle swarm over control structures),
Gauss pseudospectral collocation on IPOPT with hp mesh refinement, indirect
shooting, and universal kriging (the DACE formulation) — the C++ library's
calls on numpy arrays. Every long call releases the GIL. Errors in a request
raise ValueError with a hint; numerical outcomes are statuses on the result
(check ``accurate`` on a collocation answer, ``status`` on a swarm's).

    >>> import fieldguide as fg
    >>> problem = fg.problem("brachistochrone")
    >>> solution = fg.solve_collocation(problem)
    >>> solution.accurate, solution.objective
"""

from ._fieldguide import *  # noqa: F401,F403
from . import _fieldguide as _ext
from ._fieldguide import (
    ClosedLoopResult,
    CollocationSolution,
    ExtremalField,
    GuessFreeSolution,
    IndirectSolution,
    LawEvaluation,
    LawSelection,
    ProblemRegistry,
    SwarmSolution,
    Trajectory,
    builtin_problems,
)

__all__ = [name for name in dir(_ext) if not name.startswith("_")]

# The option structs (every class named ...Options, and the shooting guess):
# settings a user writes, so they take keywords.
_OPTION_CLASSES = tuple(
    getattr(_ext, name)
    for name in __all__
    if name.endswith("Options") or name in ("IndirectGuess", "FieldRecipe", "LawRecipe",
                                            "ShootingParameterization")
)


def _fields(obj):
    """The option names of an options object, in definition order."""
    return [
        name
        for name, value in type(obj).__dict__.items()
        if isinstance(value, property) and value.fset is not None
    ]


def _with_keywords(cls):
    """Lets ``cls(a=1, b=2)`` set options by name, refusing unknown ones."""
    plain_init = cls.__init__

    def __init__(self, **options):
        plain_init(self)
        known = _fields(self)
        for name, value in options.items():
            if name not in known:
                raise TypeError(
                    f"{cls.__name__} has no option {name!r}; its options are: {', '.join(known)}"
                )
            setattr(self, name, value)

    def __repr__(self):
        items = ", ".join(f"{name}={getattr(self, name)!r}" for name in _fields(self))
        return f"{cls.__name__}({items})"

    __init__.__doc__ = cls.__doc__
    cls.__init__ = __init__
    cls.__repr__ = __repr__


for _cls in _OPTION_CLASSES:
    _with_keywords(_cls)


def _plain(value):
    """A result's value as JSON-ready data: numbers, strings, lists and dicts."""

    import numpy as _np

    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if hasattr(type(value), "__members__"):  # a fieldguide enum
        return value.name.lower()
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, Trajectory):
        return {
            "state_names": value.state_names,
            "control_names": value.control_names,
            "t": value.t.tolist(),
            "phase": value.phase.tolist(),
            "x": value.x.tolist(),
            "u": value.u.tolist(),
            "costate": None if value.costate is None else value.costate.tolist(),
        }
    return {
        name: _plain(getattr(value, name))
        for name, attr in type(value).__dict__.items()
        if isinstance(attr, property) and not name.startswith("_")
    }


def _to_dict(self):
    """Every field of this result as plain data (arrays as lists, enums as names)."""
    return _plain(self)


def _to_json(self, indent=None):
    """The result as JSON text (see to_dict)."""
    import json as _json
    import math as _math

    def finite(v):  # JSON has no inf or nan
        if isinstance(v, float) and not _math.isfinite(v):
            return None if _math.isnan(v) else ("inf" if v > 0 else "-inf")
        if isinstance(v, list):
            return [finite(x) for x in v]
        if isinstance(v, dict):
            return {k: finite(x) for k, x in v.items()}
        return v

    return _json.dumps(finite(self.to_dict()), indent=indent)


_RESULT_CLASSES = (
    CollocationSolution,
    SwarmSolution,
    GuessFreeSolution,
    IndirectSolution,
    ExtremalField,
    LawEvaluation,
    ClosedLoopResult,
    LawSelection,
    Trajectory,
)
for _cls in _RESULT_CLASSES:
    _cls.to_dict = _to_dict
    _cls.to_json = _to_json


# Where problem() looks, in order: the plugins loaded in this session (newest
# first), then the built-in problems. A session's state, like matplotlib's
# current figure: load_problems() is the only thing that changes it.
_plugin_registries = []
_builtin_registry = None


def _registries():
    global _builtin_registry
    if _builtin_registry is None:
        _builtin_registry = builtin_problems()
    return [*_plugin_registries, _builtin_registry]


def problems():
    """Every problem problem() can build: loaded plugins' first, then the built-in ones
    (group 'seed': the dissertation's; 'classic': benchmarks from the literature)."""
    seen, out = set(), []
    for registry in _registries():
        for entry in registry.entries():
            if entry.id not in seen:
                seen.add(entry.id)
                out.append(entry)
    return out


def problem(id, **variants):
    """Builds problem `id` (a loaded plugin's before a built-in one of the same id);
    keywords are its variants (see ``problems()``). Raises ValueError for an unknown id."""
    for registry in _registries():
        if id in registry:
            return registry.make(id, **variants)
    return _registries()[-1].make(id, **variants)  # the error lists the known ids


def _entry(id):
    for registry in _registries():
        for entry in registry.entries():
            if entry.id == id:
                return entry
    _registries()[-1].make(id)  # raises, listing the known ids
    raise ValueError(f"unknown problem id {id!r}")


def field_recipe(id):
    """The field of extremals problem `id`'s source recommends (a FieldRecipe;
    the same registries as problem()). Pass it to field_options(): a field is
    made as its options say, and the problem itself carries only its box."""
    return _entry(id).field


def law_recipe(id):
    """The feedback law problem `id`'s source recommends (a LawRecipe; the same
    registries as problem()). Pass it to law_options() or selection_options():
    a law is fitted as its options say, and the problem itself carries none."""
    return _entry(id).law


def swarm_defaults(problem):
    """The SwarmSolveOptions problem's registry entry gives (the swarm its source ran and
    its control parameterization; the same registries as problem()). Default options
    without a parameterization, which only a static problem can use, when it gives none."""
    try:
        entry = _entry(problem.id)
    except ValueError:
        return SwarmSolveOptions()  # a problem of no registry
    return entry.swarm if entry.swarm is not None else SwarmSolveOptions()


def collocation_defaults(problem):
    """CollocationOptions starting from the mesh problem's registry entry recommends
    (its collocation_start; the same registries as problem()); plain defaults for a
    problem that states none or is in no registry."""
    options = CollocationOptions()
    try:
        options.start = _entry(problem.id).collocation_start
    except ValueError:
        pass  # a problem of no registry
    return options


def solve_collocation(problem, guess=None, options=None):
    """Gauss pseudospectral collocation on IPOPT (default options:
    collocation_defaults(problem)). Without a guess: a naive start; without
    options.nodes the mesh is refined until its error estimate meets
    options.refinement.tolerance. Check `accurate` on the result. Ctrl-C stops it
    (KeyboardInterrupt) at the next IPOPT iteration."""
    if options is None:
        options = collocation_defaults(problem)
    return _ext.solve_collocation(problem, guess, options)


def solve_swarm(problem, options=None):
    """The guess-free swarm over the problem's control structures (default options:
    swarm_defaults(problem)). Ctrl-C stops it after the swarm iteration in hand."""
    return _ext.solve_swarm(problem, swarm_defaults(problem) if options is None else options)


def solve_guess_free(problem, options=None):
    """Swarm restarts, each structure handed to collocation (default options: the swarm of
    swarm_defaults(problem)); the best accurate answer, or why none was."""
    if options is None:
        options = GuessFreeOptions(
            swarm=swarm_defaults(problem), collocation=collocation_defaults(problem)
        )
    return _ext.solve_guess_free(problem, options)


def solve_indirect(problem, guess=None, options=None):
    """Indirect shooting on the necessary conditions (needs the problem's optimal_control).
    Without a guess: the shooting guess of the problem's field recipe (field_recipe(id);
    the dissertation's games state one), else the costates of a collocation solve, or for a
    game the max-min swarm's checked saddle point (solve_game_by_swarm)."""
    if guess is None:
        try:
            guess = _entry(problem.id).field.shooting_guess
        except ValueError:
            guess = None  # a problem of no registry
    return _ext.solve_indirect(problem, guess, options, collocation_defaults(problem))


def load_problems(path):
    """Loads a problem plugin (a shared library built with CMake's
    fieldguide_add_problem_plugin) and returns the ids of its problems, which
    problem() then builds. A plugin's id that is also a built-in one takes
    precedence over it, with a warning."""
    import warnings

    registry = ProblemRegistry()
    ids = registry.load(str(path))
    for earlier in _registries():
        for id in ids:
            if id in earlier:
                warnings.warn(
                    f"problem plugin {path}: '{id}' now means the plugin's problem, "
                    "not the one known before",
                    stacklevel=2,
                )
    _plugin_registries.insert(0, registry)
    return ids

__all__ += [
    "problems", "problem", "load_problems", "swarm_defaults", "collocation_defaults", "solve_swarm",
    "solve_guess_free",
]
