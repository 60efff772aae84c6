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


def runtime_parameters(function):
    """Parameter names (and '*') from pybind11's signature line, e.g. 'f(a: int, *, b: str = 'x') -> None'."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1 : line.rindex(") ->")]
    names, depth, current = [], 0, ""
    for c in inside + ",":
        if c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        if c == "," and depth == 0:
            if current.strip():
                names.append(re.split(r"[:=]", current.strip())[0].strip())
            current = ""
        else:
            current += c
    return names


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
    assert set(tessella.__all__) == public(dir(native)) | {"__version__"}
    assert re.fullmatch(r"\d+\.\d+\.\d+", tessella.__version__)
