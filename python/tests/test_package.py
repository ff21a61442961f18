"""The package itself: version, docstrings with units, and type stubs that match the runtime API."""
import ast
import enum
import inspect
import pathlib
import re

import pytest

import thmc

STUB = pathlib.Path(thmc.__file__).with_name("__init__.pyi")
ROOT = pathlib.Path(__file__).resolve().parents[2]


def stub_tree():
    return ast.parse(STUB.read_text())


def test_version_matches_the_cpp_headers_and_the_distribution():
    config = (ROOT / "include" / "thmc" / "config.hpp").read_text()
    parts = [re.search(rf"^#define THMC_VERSION_{p} ([0-9]+)$", config, re.M).group(1) for p in ("MAJOR", "MINOR", "PATCH")]
    assert thmc.__version__ == ".".join(parts)
    try:
        from importlib.metadata import PackageNotFoundError, version
        assert version("thmc") == thmc.__version__
    except PackageNotFoundError:  # imported from a build tree, not installed
        pass


def test_stub_file_is_installed_with_py_typed():
    assert STUB.is_file() and STUB.with_name("py.typed").is_file()


def test_every_public_name_is_in_the_stubs():
    defined = set()
    for node in stub_tree().body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            defined.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            defined.add(node.target.id)
        elif isinstance(node, ast.Assign):
            defined.update(t.id for t in node.targets if isinstance(t, ast.Name))
    missing = sorted(set(thmc.__all__) - defined)
    assert not missing, f"not in __init__.pyi: {missing}"


def runtime_parameters(function):
    """Parameter names of a pybind11 function, from its signature line, or of a Python function."""
    if inspect.isfunction(function):
        return list(inspect.signature(function).parameters)
    first = function.__doc__.splitlines()[0]
    inside = first[first.index("(") + 1:first.rindex(") ->")]
    return [part.split(":")[0].strip() for part in re.split(r",\s*(?![^\[\(]*[\]\)])", inside) if part.strip()]


def test_stub_signatures_match_the_runtime():
    for node in stub_tree().body:
        if isinstance(node, ast.FunctionDef) and hasattr(thmc, node.name):
            stub_args = [a.arg for a in node.args.args]
            if node.args.kwonlyargs:  # keyword-only: after a bare '*', as pybind11 prints them
                stub_args += ["*"] + [a.arg for a in node.args.kwonlyargs]
            assert stub_args == runtime_parameters(getattr(thmc, node.name)), node.name


def test_stub_enums_and_named_tuples_match_the_runtime():
    for node in stub_tree().body:
        if not isinstance(node, ast.ClassDef) or not hasattr(thmc, node.name):
            continue
        runtime = getattr(thmc, node.name)
        bases = [b.attr if isinstance(b, ast.Attribute) else b.id for b in node.bases]
        if "IntEnum" in bases:
            members = {n.targets[0].id: n.value.value for n in node.body if isinstance(n, ast.Assign)}
            assert issubclass(runtime, enum.IntEnum)
            assert members == {m.name: int(m) for m in runtime}, node.name
        elif "NamedTuple" in bases:
            fields = tuple(n.target.id for n in node.body if isinstance(n, ast.AnnAssign))
            assert fields == runtime._fields, node.name


PARAMETER_CLASSES = ["ParticleParameters", "ContactParameters", "BondParameters"]


def runtime_init(cls):
    """(name, default text) of a pybind11 class's __init__ arguments after self, from its signature line."""
    first = cls.__init__.__doc__.splitlines()[0]
    inside = first[first.index("(") + 1:first.rindex(") ->")]
    parts = [part for part in re.split(r",\s*(?![^\[\(]*[\]\)])", inside) if part.strip()]
    return [(part.split(":")[0].strip(), part.partition("=")[2].strip()) for part in parts[1:]]


def attributes(cls):
    return [name for name, value in vars(cls).items() if isinstance(value, property)]


@pytest.mark.parametrize("name", PARAMETER_CLASSES)
def test_stub_parameter_classes_match_the_runtime(name):
    # The runtime keywords, defaults and attributes come from the C++ parameter tables; the stubs are
    # written by hand and must follow them.
    node = next(n for n in stub_tree().body if isinstance(n, ast.ClassDef) and n.name == name)
    runtime = getattr(thmc, name)
    assert [n.target.id for n in node.body if isinstance(n, ast.AnnAssign)] == attributes(runtime)
    init = next(n for n in node.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    arguments = runtime_init(runtime)
    assert [a.arg for a in init.args.args[1:]] == [a for a, _ in arguments]
    assert len(init.args.defaults) == len(arguments)
    for (argument, default), stub in zip(arguments, init.args.defaults):
        if not (isinstance(stub, ast.Constant) and stub.value is Ellipsis):
            assert float(default) == ast.literal_eval(stub), argument


@pytest.mark.parametrize("name", PARAMETER_CLASSES)
def test_parameter_docstrings_give_unit_range_and_default(name):
    cls = getattr(thmc, name)
    for attribute in attributes(cls):
        if attribute in ("particle", "bond"):  # a part's parameters: a class of its own, checked there
            assert isinstance(getattr(cls(), attribute), getattr(thmc, type(getattr(cls(), attribute)).__name__))
            continue
        doc = getattr(cls, attribute).__doc__
        default = getattr(cls(), attribute)
        assert re.match(r"\[[^\]]+\] must be (>|>=|in) .* \(default " + re.escape(repr(default)) + r"\): .+", doc), doc
        assert attribute + " " + doc in cls.__doc__


@pytest.mark.parametrize("model", ["full", "particle_only", "all"])
def test_state_dtype_docstring_names_every_field(model):
    dtype = thmc.state_dtype(model)
    doc = thmc.state_dtype.__doc__
    assert f"'{model}': " in doc
    for name in dtype.names:
        assert re.search(rf"\b{name} [\[(]", doc), name
        sub = dtype.fields[name][0]
        for field in sub.names or ():
            assert re.search(rf"\b{field} \[", doc), field


def test_public_functions_have_docstrings_with_units_or_equations():
    undocumented = []
    for name in thmc.__all__:
        obj = getattr(thmc, name)
        if callable(obj) and not isinstance(obj, type):
            doc = obj.__doc__ or ""
            if len(doc) < 40 or not re.search(r"\[[^\]]*\]|eq\.|eqs\.|Table", doc):
                undocumented.append(name)
    assert not undocumented, f"docstrings without a unit [..] or an equation: {undocumented}"


@pytest.mark.parametrize("name", ["Zone", "Normalisation", "BondStatus", "FailureSide", "FailureTerm"])
def test_enums_live_in_the_thmc_namespace(name):
    assert getattr(thmc, name).__module__ == "thmc"


def test_enums_print_their_names():
    zone = thmc.stability_zone(278.0, 10e6, 3.0)
    assert isinstance(zone, thmc.Zone) and str(zone) == zone.name and zone.name in ("I", "II", "III")
    assert str(thmc.FailureSide.tension) == "tension" and f"{thmc.BondStatus.intact!s}" == "intact"
    assert int(thmc.FailureSide.compression) == 1  # still an int where a code is wanted


def test_readme_examples_run(tmp_path, monkeypatch):
    readme = pathlib.Path(__file__).resolve().parents[1] / "README.md"
    blocks = re.findall(r"```python\n(.*?)```", readme.read_text(), re.S)
    assert blocks
    monkeypatch.chdir(tmp_path)  # the examples may write files
    namespace = {}
    for block in blocks:
        exec(compile(block, str(readme), "exec"), namespace)  # noqa: S102


def runtime_types(function):
    """Parameter name -> type of a pybind11 function, from its signature line."""
    first = function.__doc__.splitlines()[0]
    inside = first[first.index("(") + 1:first.rindex(") ->")]
    parts = [part.strip() for part in re.split(r",\s*(?![^\[\(]*[\]\)])", inside) if ":" in part]
    return {p.split(":")[0].strip(): p.split(":", 1)[1].split("=")[0].strip() for p in parts}


def test_help_names_the_argument_types():
    # Every argument the stub types as an array (_Array) reads numpy.typing.ArrayLike in help(), not
    # object; and no binding leaves a numeric argument untyped.
    checked = 0
    for node in stub_tree().body:
        if not (isinstance(node, ast.FunctionDef) and hasattr(thmc, node.name)):
            continue
        function = getattr(thmc, node.name)
        if inspect.isfunction(function):
            continue
        types = runtime_types(function)
        for a in node.args.args + node.args.kwonlyargs:
            if isinstance(a.annotation, ast.Name) and a.annotation.id == "_Array":
                assert types[a.arg] == "numpy.typing.ArrayLike", (node.name, a.arg, types[a.arg])
                checked += 1
    assert checked > 50
