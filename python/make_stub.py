"""Writes the type stub of fieldguide._fieldguide from the built module.

pybind11 records every function's and property's signature with its types in
the docstring's first line; this turns them into a .pyi that editors and type
checkers read. Run by the build after the module links:

    python3 make_stub.py PACKAGE_DIR    # writes PACKAGE_DIR/_fieldguide.pyi
"""

import enum
import importlib
import inspect
import re
import sys

MODULE = "fieldguide._fieldguide"


def clean(text):
    """Module-qualified names as the stub itself names them."""
    text = text.replace(MODULE + ".", "")
    text = re.sub(r"numpy\.ndarray\[numpy\.float64(\[[^\]]*\])?\]", "numpy.ndarray", text)
    text = text.replace("numpy.ndarray[int32]", "numpy.ndarray")
    # A C++ type pybind11 could not name (a signature detail, not an API) reads as Any.
    text = re.sub(r"[A-Za-z_][\w:]*::[\w:]*(<[^()]*?>)?", "Any", text)
    return text


def signatures(obj, name):
    """The 'name(args) -> type' lines of a pybind11 docstring (overloads included)."""
    doc = obj.__doc__ or ""
    found = [clean(line.strip()) for line in doc.splitlines()
             if re.match(r"^\s*(\d+\. )?" + re.escape(name) + r"\(", line)]
    return [re.sub(r"^\d+\. ", "", s) for s in found]


def summary(obj):
    """The first prose line of a docstring, for a comment above the stub entry."""
    for line in (obj.__doc__ or "").splitlines():
        line = line.strip()
        if line and "(" not in line.split(" ")[0] and not line.startswith(("Overloaded", "Members:")):
            return line
    return ""


def function_stub(name, fn, indent="", method=False):
    out = []
    sigs = signatures(fn, name)
    if not sigs:
        return [f"{indent}def {name}(*args, **kwargs): ..."]
    for sig in sigs:
        if len(sigs) > 1:
            out.append(f"{indent}@overload")
        out.append(f"{indent}def {sig}: ...")
    return out


def property_stub(name, prop, indent):
    kind = "Any"
    if prop.fget is not None:
        for sig in signatures(prop.fget, "(") + [clean((prop.fget.__doc__ or "").splitlines()[0] if prop.fget.__doc__ else "")]:
            m = re.search(r"->\s*(.+)$", sig)
            if m:
                kind = m.group(1)
                break
    lines = [f"{indent}@property", f"{indent}def {name}(self) -> {kind}: ..."]
    if prop.fset is not None:
        lines += [f"{indent}@{name}.setter", f"{indent}def {name}(self, value: {kind}) -> None: ..."]
    return lines


def class_stub(name, cls):
    lines = [f"class {name}:"]
    doc = summary(cls)
    if doc:
        lines.append(f'    """{doc}"""')
    if isinstance(getattr(cls, "__members__", None), dict):
        for member in cls.__members__:
            lines.append(f"    {member}: {name}")
    for attr, value in cls.__dict__.items():
        if attr.startswith("__") and attr not in ("__init__", "__len__", "__contains__", "__iter__"):
            continue
        if attr.startswith("_") and not attr.startswith("__"):
            continue
        if isinstance(value, property):
            lines += property_stub(attr, value, "    ")
        elif isinstance(value, staticmethod):
            lines.append("    @staticmethod")
            lines += function_stub(attr, value.__func__, "    ")
        elif inspect.isfunction(value):  # a Python-level method (keyword __init__)
            lines.append(f"    def {attr}{inspect.signature(value)}: ...".replace("**options)", "**options: Any) -> None"))
        elif callable(value) and not isinstance(value, type):
            if attr == "__init__" and not signatures(value, attr):
                continue  # results: built by the library, not by users
            lines += function_stub(attr, value, "    ")
    return lines


def main(package_dir):
    sys.path.insert(0, package_dir + "/..")
    module = importlib.import_module(MODULE)
    lines = ['"""Type stub of fieldguide._fieldguide (generated from the built module)."""',
             "from typing import Any, Callable, Dict, List, Optional, Tuple, overload",
             "import numpy", ""]
    for name, obj in sorted(vars(module).items()):
        if name.startswith("_"):
            continue
        if isinstance(obj, type):
            lines += class_stub(name, obj) + [""]
    for name, obj in sorted(vars(module).items()):
        if not name.startswith("_") and callable(obj) and not isinstance(obj, type):
            lines += function_stub(name, obj) + [""]
    lines.append(f"__version__: str")
    with open(f"{package_dir}/_fieldguide.pyi", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
