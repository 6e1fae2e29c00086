"""The type stubs (python/brink/__init__.pyi) against the module: every public name has a stub, every
stub names something that exists, and the parameters (names, kinds, defaults) agree."""
import ast
import inspect
import pathlib
import re

import numpy as np
import pytest

import brink
from conftest import SOURCE_DIR

STUB = SOURCE_DIR / "python" / "brink" / "__init__.pyi"
TREE = ast.parse(STUB.read_text(), filename=str(STUB))


def top_level(tree):
    """name -> the stub's definition (function, class, or annotated / assigned name)."""
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = node
        elif isinstance(node, ast.Assign):
            names.update({t.id: node for t in node.targets})
    return names


STUBS = top_level(TREE)
PUBLIC = {name: node for name, node in STUBS.items() if not name.startswith("_")}


def stub_parameters(function):
    """[(name, kind, default)] of a stub function; default is inspect's empty or the literal."""
    a = function.args
    positional = a.posonlyargs + a.args
    defaults = [inspect.Parameter.empty] * (len(positional) - len(a.defaults)) + [
        ast.literal_eval(d) for d in a.defaults]
    out = [(p.arg, inspect.Parameter.POSITIONAL_OR_KEYWORD, d) for p, d in zip(positional, defaults)]
    if a.vararg:
        out.append((a.vararg.arg, inspect.Parameter.VAR_POSITIONAL, inspect.Parameter.empty))
    for p, d in zip(a.kwonlyargs, a.kw_defaults):
        out.append((p.arg, inspect.Parameter.KEYWORD_ONLY,
                    inspect.Parameter.empty if d is None else ast.literal_eval(d)))
    if a.kwarg:
        out.append((a.kwarg.arg, inspect.Parameter.VAR_KEYWORD, inspect.Parameter.empty))
    return out


def module_parameters(obj):
    """The same for a Python function, or names only (kinds and defaults as the stub's cannot be
    read) for a pybind11 one, from the signature line of its docstring."""
    try:
        signature = inspect.signature(obj)
    except ValueError:  # a pybind11 builtin: "name(a: T, b: U) -> R"
        head = obj.__doc__.splitlines()[0]
        inside = re.match(r"\w+\((.*)\)", head).group(1)
        return [name.split(":")[0].strip() for name in inside.split(",") if name.strip()]
    return [(p.name, p.kind, p.default) for p in signature.parameters.values()]


def test_every_public_name_has_a_stub():
    missing = sorted(set(brink.__all__) - set(PUBLIC))
    assert not missing, f"in brink.__all__ without a stub in {STUB.name}: {missing}"


def test_every_stub_exists_and_is_public():
    for name, node in PUBLIC.items():
        assert hasattr(brink, name), name
        if isinstance(node, ast.ClassDef):
            assert inspect.isclass(getattr(brink, name)), name
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            assert name in brink.__all__, f"{name} is stubbed but not in brink.__all__"


def compare_signature(obj, stub, where):
    found = module_parameters(obj)
    expected = stub_parameters(stub)
    if found and isinstance(found[0], str):  # pybind11: names only
        expected = [name for name, _, _ in expected]
    assert found == expected, where


@pytest.mark.parametrize("name", [n for n, node in PUBLIC.items() if isinstance(node, ast.FunctionDef)])
def test_function_parameters_match(name):
    compare_signature(getattr(brink, name), PUBLIC[name], name)


def instances():
    """One object of each class, to look up what instances carry (Frame.time, say)."""
    rng = np.random.default_rng(0)
    cube = np.stack(np.meshgrid(*[np.arange(6.0)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    angles = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    disk = np.concatenate([np.column_stack([r * np.cos(angles), r * np.sin(angles)]) for r in (4, 5, 6)])
    points = rng.random((60, 3))
    return {
        "Result": brink.find_boundary(points, 0.3),
        "Evaluation": brink.evaluate([1, 0], [1, 1]),
        "Score": brink.compare(points, 0.3, methods="hpr")[0],
        "Mesh": brink.colorfield_surface(cube + rng.uniform(-0.1, 0.1, cube.shape), 1.0),
        "Curves": brink.reconstruct_curves(disk, 1.0),
        "Detector": brink.Detector(1.0),
        "Frame": brink.Frame(points, {}),
    }


def class_members(node):
    """Methods, properties and annotated attributes of a stubbed class."""
    names = {}
    for item in node.body:
        if isinstance(item, ast.FunctionDef):
            names[item.name] = item
        elif isinstance(item, ast.AnnAssign):
            names[item.target.id] = item
    return names


def own_public_members(cls, instance):
    """Public names of a class and its instances, less those its builtin bases (tuple, object) give."""
    inherited = set()
    for base in cls.__mro__[1:]:
        if base.__module__ == "builtins":
            inherited |= set(dir(base))
    return {n for n in dir(instance) if not n.startswith("_") and n not in inherited}


def test_classes_match_their_stubs():
    examples = instances()
    for name, node in PUBLIC.items():
        if not isinstance(node, ast.ClassDef) or name not in examples:
            continue
        cls, members = getattr(brink, name), class_members(node)
        unstubbed = own_public_members(cls, examples[name]) - set(members)
        assert not unstubbed, f"{name}: members without a stub: {sorted(unstubbed)}"
        for member, item in members.items():
            assert hasattr(examples[name], member), f"{name}.{member}"
            function = getattr(cls, member, None)
            if isinstance(item, ast.FunctionDef) and inspect.isfunction(function):
                stub = stub_parameters(item)
                assert module_parameters(function) == stub, f"{name}.{member}"


def test_the_exceptions_and_the_warning_derive_as_stubbed():
    bases = {"ValueError": ValueError, "RuntimeError": RuntimeError, "UserWarning": UserWarning}
    derived = {name: node.bases[0].id for name, node in PUBLIC.items()
               if isinstance(node, ast.ClassDef) and node.bases and isinstance(node.bases[0], ast.Name)}
    assert set(derived) >= {"InputError", "InternalError", "BoundaryFractionWarning"}
    for name, base in derived.items():
        assert issubclass(getattr(brink, name), bases[base]), name


def test_the_stubs_and_py_typed_lie_beside_the_module():
    package = pathlib.Path(brink.__file__).parent
    assert (package / "__init__.pyi").read_bytes() == STUB.read_bytes()
    assert (package / "py.typed").exists()


def test_a_type_checker_reads_the_stubs(tmp_path, monkeypatch):
    api = pytest.importorskip("mypy.api")
    monkeypatch.setenv("MYPYPATH", str(pathlib.Path(brink.__file__).parents[1]))  # the package as imported
    use = tmp_path / "use.py"
    use.write_text("import brink\n"
                   "flags = brink.detect([[0.0, 0.0, 0.0]], 'auto', threads=2)\n"
                   "frame = brink.read('f.ply')\n"
                   "rho: float = frame.rho\n"
                   "brink.detect(frame.points, None)\n")  # the one error a checker should find
    out, _, status = api.run([str(use), "--no-incremental", "--cache-dir", str(tmp_path / "cache")])
    assert status == 1, out
    errors = [line for line in out.splitlines() if ": error:" in line]
    assert len(errors) == 1 and "use.py:5:" in errors[0] and '"None"' in errors[0], out
