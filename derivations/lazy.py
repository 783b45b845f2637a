"""Names a package loads from its modules only when first used (PEP 562), so that importing the package stays cheap.

``granular-moduli --help`` must not load every solver, and checking one claim in a chapter must not
load the ledger's exports: ``solve``, ``homogenize``, ``packing_moduli`` and ``ledger`` name where
each of their public names lives, and ``lazy_names`` gives them the module ``__getattr__`` and
``__dir__`` that import a module when one of its names is first asked for (and keep the value).

>>> getattr_, dir_ = lazy_names("derivations.solve", {"SOLVERS": "choice"})
>>> getattr_("SOLVERS")
('direct', 'multigrid', 'petsc', 'auto')
>>> "SOLVERS" in dir_()
True
"""
import importlib
import sys

__all__ = ["lazy_names"]


def lazy_names(package, where):
    """(``__getattr__``, ``__dir__``) for the package named ``package``, whose names live in the modules ``where`` maps
    them to ({name: submodule}).

    >>> getattr_, _ = lazy_names("derivations.solve", {"SOLVERS": "choice"})
    >>> getattr_("nothing")
    Traceback (most recent call last):
    ...
    AttributeError: module 'derivations.solve' has no attribute 'nothing'
    """
    def __getattr__(name):
        if name in where:
            value = getattr(importlib.import_module(f".{where[name]}", package), name)
            setattr(sys.modules[package], name, value)  # found once: later look-ups do not come here
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__():
        return sorted(set(vars(sys.modules[package])) | set(where))

    return __getattr__, __dir__
