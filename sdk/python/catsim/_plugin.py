"""The `python` plugin's helpers: loading an instance's class, and its errors as one line."""
import importlib
import importlib.util
import os
import sys
import traceback

from . import _catsim

_here = os.path.dirname(os.path.abspath(__file__))
_loaded = {}


def load_class(module, cls_name):
    """the class `cls_name` of `module`: a .py file (relative to the working directory) or a
    module name on sys.path"""
    if module.endswith(".py") or os.sep in module:
        path = os.path.abspath(module)
        if not os.path.isfile(path):
            raise _catsim.Error(f"python: module {module}: no such file")
        mod = _loaded.get(path)
        if mod is None:
            # its folder first on the path, so it imports the files beside it
            folder = os.path.dirname(path)
            if folder not in sys.path:
                sys.path.insert(0, folder)
            name = "catsim_user_" + os.path.splitext(os.path.basename(path))[0]
            spec = importlib.util.spec_from_file_location(name, path)
            mod = importlib.util.module_from_spec(spec)
            sys.modules[name] = mod
            try:
                spec.loader.exec_module(mod)
            except BaseException:
                del sys.modules[name]
                raise
            _loaded[path] = mod
        where = path
    else:
        mod = importlib.import_module(module)
        where = getattr(mod, "__file__", module)
    cls = getattr(mod, cls_name, None)
    if cls is None or not isinstance(cls, type):
        found = sorted(n for n, v in vars(mod).items() if isinstance(v, type) and v.__module__ == mod.__name__)
        raise _catsim.Error(f"{where}: python: module {module} has no class {cls_name!r}"
                            f" (its classes: {', '.join(found) or 'none'})")
    step = getattr(cls, "step", None)
    if not callable(step):
        line = _line_of(cls)
        raise _catsim.Error(f"{where}{line}: python: class {cls_name} has no step(self, ctx) method")
    return cls


def _line_of(cls):
    try:
        import inspect
        return f":{inspect.getsourcelines(cls)[1]}"
    except (OSError, TypeError):
        return ""


def error_line(exc, what, tb=None):
    """`file:line: what: Type: words` for the innermost frame outside catsim's own files"""
    words = " ".join(str(exc).split()) or type(exc).__name__
    kind = type(exc).__name__ if not isinstance(exc, _catsim.Error) else "catsim.Error"
    if isinstance(exc, SyntaxError) and exc.filename:
        return f"{exc.filename}:{exc.lineno}: {what}: SyntaxError: {exc.msg}"
    frames = [f for f in traceback.extract_tb(tb or exc.__traceback__)
              if not os.path.abspath(f.filename).startswith(_here + os.sep) and not f.filename.startswith("<frozen")]
    if isinstance(exc, _catsim.Error) and not frames:
        return words
    if frames:
        f = frames[-1]
        return f"{f.filename}:{f.lineno}: {what}: {kind}: {words}"
    return f"{what}: {kind}: {words}"
