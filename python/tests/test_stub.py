"""python/knotspan/__init__.pyi against the module: every name it declares exists, and the option classes'
fields and defaults are the compiled ones (which are the C++ structs' defaults)."""
import ast
import os

import pytest

import knotspan

STUB = os.path.join(os.path.dirname(__file__), "..", "knotspan", "__init__.pyi")


def stub_tree():
    with open(STUB) as f:
        return ast.parse(f.read())


def classes():
    return {node.name: node for node in stub_tree().body if isinstance(node, ast.ClassDef)}


def test_every_declared_name_exists():
    tree = stub_tree()
    for node in tree.body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            assert hasattr(knotspan, node.name), node.name
            assert node.name in knotspan.__all__, node.name
        if isinstance(node, ast.ClassDef):
            runtime = getattr(knotspan, node.name)
            for member in node.body:
                name = getattr(member, "name", None) or getattr(getattr(member, "target", None), "id", None)
                if name:
                    assert hasattr(runtime, name), f"{node.name}.{name}"


@pytest.mark.parametrize("name", ["ProblemOptions", "VerifyOptions", "SimOptions", "ExecutionOptions"])
def test_option_fields_and_defaults_match(name):
    cls = classes()[name]
    fields = [m.target.id for m in cls.body if isinstance(m, ast.AnnAssign)]
    runtime = getattr(knotspan, name)()
    assert fields == list(runtime.__getstate__().keys())
    init = next(m for m in cls.body if isinstance(m, ast.FunctionDef) and m.name == "__init__")
    defaults = {a.arg: ast.literal_eval(d) for a, d in zip(init.args.kwonlyargs, init.args.kw_defaults)}
    assert list(defaults) == fields
    for field, value in defaults.items():
        assert getattr(runtime, field) == value, f"{name}.{field}"


def compiled_parameters(doc):
    """Parameter names of pybind11's signature line, split at '*' into (positional, keyword-only)."""
    line = doc.strip().splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    names, depth, part = [], 0, ""
    for c in inside + ",":
        depth += c in "[(" and 1 or 0
        depth -= c in "])" and 1 or 0
        if c == "," and depth == 0:
            names.append(part.strip().split(":")[0].split("=")[0].strip())
            part = ""
        else:
            part += c
    names = [n for n in names if n and n != "self"]
    if "*" in names:
        return names[:names.index("*")], names[names.index("*") + 1:]
    return names, []


def stub_parameters(fn):
    positional = [a.arg for a in fn.args.posonlyargs + fn.args.args if a.arg != "self"]
    return positional, [a.arg for a in fn.args.kwonlyargs]


def stub_signatures():
    """(label, stub function node, compiled callable) of every function and method the compiled module defines."""
    for node in stub_tree().body:
        if isinstance(node, ast.FunctionDef) and hasattr(knotspan._knotspan, node.name):
            yield node.name, node, getattr(knotspan._knotspan, node.name)
        if isinstance(node, ast.ClassDef) and hasattr(knotspan._knotspan, node.name):
            for m in node.body:
                if isinstance(m, ast.FunctionDef) and not any(
                        isinstance(d, ast.Name) and d.id in ("property", "staticmethod") for d in m.decorator_list):
                    runtime = getattr(getattr(knotspan._knotspan, node.name), m.name, None)
                    if runtime is not None and (runtime.__doc__ or "").lstrip().startswith(m.name + "("):
                        yield f"{node.name}.{m.name}", m, runtime


def test_every_stub_signature_takes_the_compiled_parameters():
    # The stub's Robot.__init__ once lacked `tool`, so mypy refused a valid call: every signature, not that one.
    checked = 0
    for label, fn, runtime in stub_signatures():
        compiled = compiled_parameters(runtime.__doc__)
        if compiled == (["**kwargs"], []):
            continue  # the option classes take keywords: checked field by field above
        assert stub_parameters(fn) == compiled, label
        checked += 1
    assert checked >= 10


def test_mypy_accepts_the_examples_and_the_documented_calls():
    mypy = pytest.importorskip("mypy.api", reason="Debian's python3-mypy is not installed (scripts/setup-debian.sh)")
    root = os.path.join(os.path.dirname(__file__), "..", "..")
    examples = sorted(os.path.join(root, "examples", "python", f)
                      for f in os.listdir(os.path.join(root, "examples", "python")) if f.endswith(".py"))
    out, err, status = mypy.run(["--config-file", os.path.join(root, "python", "mypy.ini"),
                                 os.path.join(os.path.dirname(__file__), "stub_calls.py")] + examples)
    assert status == 0, out + err


def test_every_public_name_has_a_docstring():
    undocumented = [name for name in knotspan.__all__ if name != "__version__"
                    and callable(getattr(knotspan, name)) and not (getattr(knotspan, name).__doc__ or "").strip()]
    assert undocumented == []
