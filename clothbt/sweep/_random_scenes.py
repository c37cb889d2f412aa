"""`--random N`: scenes from the scene generator, written to DIR/scenes/ and validated."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from ._plan import BadScene, RunSpec, SweepSetupError, plan_runs
from ._scene_params import drawn_parameters


def plan_random_scenes(
    count: int,
    difficulty: str,
    robots: Sequence[Path],
    *,
    out_dir: Path,
    tree_file: Path,
    features: str,
    sweep_seed: int,
) -> tuple[list[RunSpec], list[BadScene]]:
    """Scenes with generator seeds sweep_seed, sweep_seed + 1, ...: `clothbt scenes random
    --seed S` makes the same scene again. The files are kept in DIR/scenes/."""
    try:
        from ..scenegen import generate_scene
    except ImportError:
        raise SweepSetupError(
            "--random needs the scene generator (clothbt.scenegen), which this installation "
            "does not have; sweep over scene files with --scenes instead"
        ) from None
    import yaml

    from ..config import ConfigError, load_scene

    folder = out_dir / "scenes"
    folder.mkdir(parents=True, exist_ok=True)
    scenes, bad = [], []
    for index in range(count):
        scene_seed = sweep_seed + index
        key = f"{difficulty}-s{scene_seed}"
        path = folder / f"{key}.yaml"
        text = yaml.safe_dump(generate_scene(scene_seed, difficulty), sort_keys=False)
        if not path.is_file() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
        try:
            config = load_scene(path)
        except ConfigError as exc:  # a generator bug: report it like a bad scene file
            bad.append(BadScene(str(path), str(exc)))
            continue
        extra = {
            "difficulty": difficulty,
            "scene_seed": scene_seed,
            "scene_text": text,
            "params": drawn_parameters(config),
        }
        scenes.append((key, path, str(path), extra))
    runs = plan_runs(
        scenes,
        robots,
        tree_text=tree_file.read_text(encoding="utf-8"),
        features=features,
        sweep_seed=sweep_seed,
    )
    return runs, bad
