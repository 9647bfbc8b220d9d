"""load_scenario(): the C++ loader with `--set` overrides given as a dict."""

import math
import os

from . import _starling


def yaml_value(value):
    """A Python value as the YAML text `--set key=value` would carry."""
    if hasattr(value, "item") and not isinstance(value, (list, tuple, dict)):  # NumPy scalars
        value = value.item()
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        return repr(value)  # shortest text that reads back to the same double
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple)) or (hasattr(value, "tolist") and not isinstance(value, dict)):
        items = value.tolist() if hasattr(value, "tolist") else value
        return "[" + ", ".join(yaml_value(v) for v in items) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {yaml_value(v)}" for k, v in value.items()) + "}"
    raise TypeError(f"override value {value!r}: expected a number, bool, str, None, list or dict")


def override_entries(overrides):
    """(key.path, YAML text, origin) triples from a dict or from "key.path=value" strings."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [(str(k), yaml_value(v), "") for k, v in overrides.items()]
    if isinstance(overrides, str):
        overrides = [overrides]
    return [_starling._parse_override(s) + ("",) for s in overrides]


def load_scenario(path, overrides=None):
    """Loads and validates a scenario file exactly as `starling run` does.

    overrides: {"key.path": value} (or ["key.path=value", ...]), applied in order like
    `--set`; values are written as YAML, so lists and numbers keep their type.
    Raises ScenarioError with `file:line:col: key.path: expected ...` on any problem.
    """
    return _starling._load_scenario(os.fspath(path), override_entries(overrides))
