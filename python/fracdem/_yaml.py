"""A scenario given as a dict, written as the YAML text the scenario reader takes, with the key path
each line holds (so that a problem is named by its key, not by a line of a text the user never saw)."""
import json
import math
import numbers
import os


def _scalar(v, path):
    if v is None:
        return "null"
    if isinstance(v, bool) or type(v).__name__ == "bool_":
        return "true" if v else "false"
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, os.PathLike):
        return json.dumps(os.fspath(v))
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if not isinstance(v, numbers.Real):
        raise ValueError(f"scenario key {path}: {v!r} is not a number, a string, a bool, a list or a dict")
    x = float(v)
    if math.isnan(x):
        return ".nan"
    if math.isinf(x):
        return ".inf" if x > 0 else "-.inf"
    return repr(x)


def _is_list(v):
    return isinstance(v, (list, tuple)) or hasattr(v, "tolist") and not hasattr(v, "items") and \
        getattr(v, "ndim", 0) > 0


def _flat(v):
    """Whether a list holds only scalars and lists of them (written on one line)."""
    return all(_flat(x) if _is_list(x) else not isinstance(x, dict) for x in (v.tolist() if hasattr(v, "tolist") else v))


def _flow(v, path):
    if _is_list(v):
        items = v.tolist() if hasattr(v, "tolist") else v
        return "[" + ", ".join(_flow(x, f"{path}[{k}]") for k, x in enumerate(items)) + "]"
    return _scalar(v, path)


def to_yaml(d):
    """(text, keys): the YAML text of dict d and, per line, the key path it holds."""
    lines, keys = [], []

    def emit(text, path):
        lines.append(text)
        keys.append(path)

    def value(pad, head, v, path):
        if isinstance(v, dict):
            if not v:
                emit(f"{pad}{head} {{}}", path)
            else:
                emit(f"{pad}{head}", path)
                mapping(v, pad + "  ", path)
        elif _is_list(v) and not _flat(v):
            emit(f"{pad}{head}", path)
            for k, x in enumerate(v.tolist() if hasattr(v, "tolist") else v):
                value(pad + "  ", "-", x, f"{path}[{k}]")
        else:
            emit(f"{pad}{head} {_flow(v, path)}", path)

    def mapping(m, pad, path):
        for k, v in m.items():
            if not isinstance(k, str):
                raise ValueError(f"scenario key {path + '.' if path else ''}{k!r}: keys are strings")
            value(pad, f"{json.dumps(k)}:", v, f"{path}.{k}" if path else k)

    if not isinstance(d, dict):
        raise ValueError(f"a scenario is a dict (or a file's path), got {type(d).__name__}")
    mapping(d, "", "")
    return "\n".join(lines) + "\n", keys
