"""The plan of a sweep: which runs, their ids and seeds, and the scenes that could not load.

A run is one (scene, robot) pair. Its id names its folder (`runs/<run id>/`) and its line in
results.jsonl, so the same command plans the same ids again (resume). Its seed comes from
the sweep seed and the run id alone: a run's numbers do not depend on how many workers ran
the sweep or in which order the runs finished.
"""

from __future__ import annotations

import glob
import hashlib
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ClothbtError
from ._scene_params import drawn_parameters

PROJECT_ROOT = Path(__file__).resolve().parents[2]


class SweepSetupError(ClothbtError):
    """A mistake that stops the whole sweep before any run (the CLI exits 2)."""


@dataclass(frozen=True)
class RunSpec:
    """One planned run: everything a worker needs besides the sweep's shared options."""

    run_id: str
    scene: str  # the scene file as the user named it (or the generated file)
    scene_file: str  # absolute path
    robot: str  # the robot's name (file stem)
    robot_file: str  # absolute path
    seed: int  # the run's seed, from the sweep seed and the run id
    difficulty: str | None = None  # generated scenes: normal | hard
    scene_seed: int | None = None  # generated scenes: the generator's seed
    scene_text: str | None = None  # generated scenes: the YAML, for nodes that cannot see DIR
    params: dict[str, Any] = field(default_factory=dict)  # drawn parameters, for the plots
    inputs: dict[str, Any] = field(default_factory=dict)  # digests: same inputs, same run


@dataclass(frozen=True)
class BadScene:
    file: str
    message: str  # names the file and the field (ConfigError text)


@dataclass
class SweepPlan:
    tree_file: Path
    features: str
    seed: int
    runs: list[RunSpec]
    bad_scenes: list[BadScene]
    plugin_dirs: tuple[Path, ...] = ()


def derive_seed(sweep_seed: int, run_id: str) -> int:
    """A 31-bit seed that depends only on the sweep seed and the run id."""
    digest = hashlib.sha256(f"clothbt-sweep:{sweep_seed}:{run_id}".encode()).digest()
    return int.from_bytes(digest[:4], "big") & 0x7FFFFFFF


def digest_text(text: str | bytes) -> str:
    data = text.encode() if isinstance(text, str) else text
    return hashlib.sha256(data).hexdigest()[:16]


def resolve_input(path: Path) -> Path:
    """A relative path missing from the working directory is looked up in the project
    (so `robots/a1_gluon.yaml` works from anywhere, as with `clothbt run`)."""
    if path.is_absolute() or path.exists():
        return path
    candidate = PROJECT_ROOT / path
    return candidate if candidate.exists() else path


def expand_scene_patterns(patterns: Sequence[str]) -> list[Path]:
    """Files and globs (`scenes/*.yaml`, `**` allowed), in the order given, each glob
    sorted, duplicates dropped. A pattern that matches nothing is an error."""
    found: list[Path] = []
    for pattern in patterns:
        if glob.has_magic(pattern):
            matches = sorted(Path(p) for p in glob.glob(pattern, recursive=True))
            if not matches:
                matches = sorted(Path(p) for p in glob.glob(str(resolve_input(Path(pattern)))))
            if not matches:
                raise SweepSetupError(f"--scenes {pattern}: no file matches this pattern")
            found.extend(m for m in matches if m.is_file())
        else:
            path = resolve_input(Path(pattern))
            if not path.is_file():
                raise SweepSetupError(f"--scenes {pattern}: file not found")
            found.append(path)
    unique: dict[Path, Path] = {}
    for path in found:
        unique.setdefault(path.resolve(), path)
    return list(unique.values())


def safe_id(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", text).strip("-") or "run"


def scene_keys(paths: Sequence[Path]) -> list[str]:
    """Short unique names: the file stem, or the path without suffix where stems collide."""
    stems = [p.stem for p in paths]
    keys = []
    for path, stem in zip(paths, stems, strict=True):
        keys.append(safe_id(stem if stems.count(stem) == 1 else str(path.with_suffix(""))))
    return keys


def plan_runs(
    scenes: Sequence[tuple[str, Path, str, dict[str, Any]]],
    robots: Sequence[Path],
    *,
    tree_text: str,
    features: str,
    sweep_seed: int,
) -> list[RunSpec]:
    """Every scene times every robot. `scenes`: (key, file, shown name, extra fields)."""
    robot_keys = scene_keys(list(robots))
    runs = []
    for key, scene_file, shown, extra in scenes:
        scene_text = scene_file.read_text(encoding="utf-8")
        for robot_key, robot_file in zip(robot_keys, robots, strict=True):
            run_id = f"{key}__{robot_key}"
            seed = derive_seed(sweep_seed, run_id)
            inputs = {
                "tree_sha": digest_text(tree_text),
                "scene_sha": digest_text(scene_text),
                "robot_sha": digest_text(robot_file.read_bytes()),
                "features": features,
                "seed": seed,
            }
            runs.append(
                RunSpec(
                    run_id=run_id,
                    scene=shown,
                    scene_file=str(scene_file.resolve()),
                    robot=robot_key,
                    robot_file=str(robot_file.resolve()),
                    seed=seed,
                    inputs=inputs,
                    **extra,
                )
            )
    return runs


def load_scene_files(paths: Sequence[Path]) -> tuple[list[Any], list[BadScene]]:
    """(path, SceneConfig) for the scenes that load; the others as BadScene."""
    from ..config import ConfigError, load_scene

    good, bad = [], []
    for path in paths:
        try:
            good.append((path, load_scene(path)))
        except ConfigError as exc:
            bad.append(BadScene(str(path), str(exc)))
    return good, bad


def plan_from_scene_files(
    patterns: Sequence[str],
    robots: Sequence[Path],
    *,
    tree_file: Path,
    features: str,
    sweep_seed: int,
) -> tuple[list[RunSpec], list[BadScene]]:
    paths = expand_scene_patterns(patterns)
    loaded, bad = load_scene_files(paths)
    keys = scene_keys([p for p, _ in loaded])
    scenes = [
        (key, path, str(path), {"params": drawn_parameters(config)})
        for key, (path, config) in zip(keys, loaded, strict=True)
    ]
    runs = plan_runs(
        scenes,
        robots,
        tree_text=tree_file.read_text(encoding="utf-8"),
        features=features,
        sweep_seed=sweep_seed,
    )
    return runs, bad
