"""Finds the texgraph Python module: already importable, or installed beside the add-on's zip
(the folders recorded in _site.py when the zip was built or installed), or named by the
TEXGRAPH_PYTHONPATH environment variable."""
import importlib
import os
import sys

_texgraph = None
_error = ""


def _candidates():
    env = os.environ.get("TEXGRAPH_PYTHONPATH", "")
    dirs = [d for d in env.split(os.pathsep) if d]
    try:
        from . import _site

        dirs += list(_site.MODULE_DIRS)
    except ImportError:
        pass
    return dirs


def texgraph():
    """The module, or raises RuntimeError saying where it was looked for."""
    global _texgraph, _error
    if _texgraph is not None:
        return _texgraph
    try:
        _texgraph = importlib.import_module("texgraph")
        return _texgraph
    except ImportError as e:
        _error = str(e)
    for d in _candidates():
        if os.path.isdir(d) and d not in sys.path:
            sys.path.append(d)
        try:
            _texgraph = importlib.import_module("texgraph")
            return _texgraph
        except ImportError as e:
            _error = str(e)
    raise RuntimeError("the texgraph Python module was not found (looked on sys.path and in "
                       f"{', '.join(_candidates()) or 'no recorded folder'}; set TEXGRAPH_PYTHONPATH): {_error}")


def available():
    try:
        texgraph()
        return True
    except RuntimeError:
        return False
