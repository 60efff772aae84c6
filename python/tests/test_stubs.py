"""The type stubs (tessella/_tessella.pyi) name every function, parameter and attribute of the
compiled module, and nothing it lacks; every function and class has a docstring."""
import ast
import pathlib
import re

import tessella
import tessella._tessella as native

STUB = pathlib.Path(tessella.__file__).with_name("_tessella.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def runtime_arguments(function):
    """The parameters of pybind11's signature line ('f(a: int, *, b: str = 'x') -> None'), split at
    the commas outside brackets: ['a: int', '*', "b: str = 'x'"]."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1 : line.rindex(") ->")]
    arguments, depth, current = [], 0, ""
    for c in inside + ",":
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        if c == "," and depth == 0:
            if current.strip():
                arguments.append(current.strip())
            current = ""
        else:
            current += c
    return arguments


def runtime_parameters(function):
    """Parameter names (and '*') from pybind11's signature line."""
    return [re.split(r"[:=]", argument)[0].strip() for argument in runtime_arguments(function)]


def runtime_defaults(function):
    """{parameter: default} from pybind11's signature line, each default read as a Python literal."""
    defaults = {}
    for argument in runtime_arguments(function):
        if "=" in argument:
            name, value = argument.split("=", 1)
            defaults[re.split(r":", name.strip())[0].strip()] = ast.literal_eval(value.strip())
    return defaults


def stub_defaults(node):
    positional = node.args.posonlyargs + node.args.args
    defaults = {a.arg: ast.literal_eval(d) for a, d in zip(positional[len(positional) - len(node.args.defaults):], node.args.defaults)}
    defaults.update({a.arg: ast.literal_eval(d) for a, d in zip(node.args.kwonlyargs, node.args.kw_defaults) if d is not None})
    return defaults


def stub_parameters(node):
    names = [a.arg for a in node.args.posonlyargs + node.args.args]
    if node.args.kwonlyargs:
        names += ["*"] + [a.arg for a in node.args.kwonlyargs]
    return names


def public(names):
    return {n for n in names if not n.startswith("_")}


def test_every_function_is_stubbed_with_its_parameters():
    functions = {n.name: n for n in stub_tree().body if isinstance(n, ast.FunctionDef)}
    runtime = {n for n in public(dir(native)) if callable(getattr(native, n)) and not isinstance(getattr(native, n), type)}
    assert runtime == set(functions)
    for name in runtime:
        assert runtime_parameters(getattr(native, name)) == stub_parameters(functions[name]), name
        assert len(getattr(native, name).__doc__.splitlines()) > 2, f"{name} has no docstring"


def test_every_default_in_the_stubs_is_the_runtime_default():
    # The binding takes its defaults from the library's settings (RationalizeSettings, the CLI's
    # defaults); a stub that says otherwise would mislead every editor that shows it.
    functions = {n.name: n for n in stub_tree().body if isinstance(n, ast.FunctionDef)}
    compared = 0
    for name, node in functions.items():
        runtime = runtime_defaults(getattr(native, name))
        assert runtime == stub_defaults(node), name
        compared += len(runtime)
    assert compared > 20
    assert runtime_defaults(native.rationalize)["max_iterations"] == 10000


def test_every_class_attribute_is_stubbed():
    classes = {n.name: n for n in stub_tree().body if isinstance(n, ast.ClassDef)}

    def stub_members(name):
        node = classes[name]
        members = set()
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                members.add(item.name)
            elif isinstance(item, ast.AnnAssign):
                members.add(item.target.id)
        for base in node.bases:
            if isinstance(base, ast.Name) and base.id in classes:
                members |= stub_members(base.id)
        return members

    runtime = {n for n in public(dir(native)) if isinstance(getattr(native, n), type)}
    assert runtime == public(classes)
    for name in runtime:
        assert public(dir(getattr(native, name))) == public(stub_members(name)), name
        assert getattr(native, name).__doc__, f"{name} has no docstring"


def test_the_package_exports_the_module():
    # sweep and SweepResult are pure Python (tessella/sweep.py) over the compiled module's _sweep_* calls.
    assert set(tessella.__all__) == public(dir(native)) | {"__version__", "sweep", "SweepResult"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", tessella.__version__)
