"""A generated scene as YAML text: short lists on one line, a header saying where it came
from (loads back with `clothbt.config.load_scene`)."""

from __future__ import annotations

import yaml


class _SceneDumper(yaml.SafeDumper):
    """Lists of numbers and small mappings in flow style, the way the shipped scenes read."""


def _represent_list(dumper: yaml.SafeDumper, data: list) -> yaml.Node:
    flat = all(isinstance(v, (int, float, str, list)) for v in data) and len(str(data)) < 60
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


def _represent_dict(dumper: yaml.SafeDumper, data: dict) -> yaml.Node:
    flat = all(not isinstance(v, dict) for v in data.values()) and len(str(data)) < 90
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=flat)


_SceneDumper.add_representer(list, _represent_list)
_SceneDumper.add_representer(dict, _represent_dict)


def scene_yaml(scene: dict, header: str = "") -> str:
    """`scene` (a `generate_scene` dict) as YAML, `header` lines first as comments."""
    body = yaml.dump(scene, Dumper=_SceneDumper, sort_keys=False, width=100)
    comments = "".join(f"# {line}\n" for line in header.splitlines())
    return comments + body
