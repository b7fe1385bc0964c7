"""Every public definition says what it is: module-level functions and classes, and the
methods of public classes (a method overriding a documented one inherits its text)."""

import importlib
import inspect
import pkgutil

import terrasketch


def _modules():
    for info in pkgutil.walk_packages(terrasketch.__path__, "terrasketch."):
        if ".app.static" in info.name or info.name.endswith("__main__"):
            continue
        yield importlib.import_module(info.name)


def _undocumented():
    missing = []
    for mod in _modules():
        for name, obj in vars(mod).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != mod.__name__:
                continue
            if not (inspect.isfunction(obj) or inspect.isclass(obj)):
                continue
            if not inspect.getdoc(obj):
                missing.append(f"{mod.__name__}.{name}")
            if inspect.isclass(obj):
                for attr, member in vars(obj).items():
                    if attr.startswith("_"):
                        continue
                    fn = member.fget if isinstance(member, property) else getattr(member, "__func__", member)
                    if inspect.isfunction(fn) and not inspect.getdoc(member if isinstance(member, property) else
                                                                     getattr(obj, attr)):
                        missing.append(f"{mod.__name__}.{name}.{attr}")
    return missing


def test_every_public_definition_has_a_docstring():
    missing = _undocumented()
    assert not missing, f"{len(missing)} without a docstring: {missing}"
