"""The package's surface: version, docstrings on every function and the .pyi stub in step with the
module."""
import ast
import inspect
import os
import types

import motid
from motid import _motid


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


# What the package exports: the bindings and its pure-Python functions and classes.
EXPORTED = {n for n in public(motid) if not isinstance(getattr(motid, n), types.ModuleType)}


def stub_tree():
    with open(os.path.join(os.path.dirname(motid.__file__), "__init__.pyi")) as f:
        return ast.parse(f.read())


def test_version_is_the_project_version():
    assert motid.__version__.count(".") == 2 and motid.__version__ == _motid.__version__


def test_every_function_and_method_has_a_docstring():
    missing = []
    assert public(_motid) <= EXPORTED and {"load", "optimize", "Result"} <= EXPORTED
    for name in EXPORTED:
        obj = getattr(motid, name)
        if inspect.isclass(obj):
            members = [(f"{name}.{m}", getattr(obj, m)) for m in public(obj)]
            if not (obj.__doc__ or "").strip():
                missing.append(name)
        else:
            members = [(name, obj)]
        for full, member in members:
            if callable(member) or isinstance(member, property):
                if not (member.__doc__ or "").strip():
                    missing.append(full)
    assert missing == []


def test_stub_declares_exactly_the_module():
    tree = stub_tree()
    declared = {node.name for node in tree.body if isinstance(node, (ast.FunctionDef, ast.ClassDef))}
    declared |= {t.id for node in tree.body if isinstance(node, ast.AnnAssign)
                 for t in [node.target]}
    helpers = {"ArrayLike", "Array", "LinkArg", "__version__"}
    assert declared - helpers == EXPORTED
    classes = {node.name: node for node in tree.body if isinstance(node, ast.ClassDef)}
    for name, node in classes.items():
        in_stub = {n.name for n in node.body
                   if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        cls = getattr(motid, name)
        own = {m for m in public(cls) if m in cls.__dict__}
        assert own == in_stub, name
