"""Building blocks shared by the robot and scene models: strict base, vectors, file paths."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path
from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, PrivateAttr, ValidationInfo

PYBULLET_DATA_PREFIX = "pybullet_data/"

PositiveFloat = Annotated[float, Field(gt=0.0)]
NonNegativeFloat = Annotated[float, Field(ge=0.0)]
Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]
PositiveVec2 = tuple[PositiveFloat, PositiveFloat]


class StrictModel(BaseModel):
    """Unknown keys are errors; models are immutable once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True)


def resolve_path(text: str, base_dir: Path | None) -> Path:
    """Resolve a path written in a YAML file.

    ``pybullet_data/<p>`` names a file shipped with PyBullet; any other relative path is
    relative to the directory of the file that contains it.
    """
    if text.startswith(PYBULLET_DATA_PREFIX):
        return pybullet_data_folder() / text[len(PYBULLET_DATA_PREFIX) :]
    path = Path(os.path.expanduser(text))
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    return path.resolve()


def pybullet_data_folder() -> Path:
    """The folder of the `pybullet_data` package (shipped with PyBullet), found without
    importing it: the configuration layer needs no simulator."""
    spec = importlib.util.find_spec("pybullet_data")
    if spec is None or not spec.submodule_search_locations:
        raise ValueError(
            "'pybullet_data/...' names a file shipped with PyBullet, which is not installed "
            "(pip install pybullet), or write the file's own path"
        )
    return Path(next(iter(spec.submodule_search_locations)))


def _existing_file(value: str, info: ValidationInfo) -> str:
    base_dir = (info.context or {}).get("base_dir")
    path = resolve_path(value, Path(base_dir) if base_dir is not None else None)
    if not path.is_file():
        raise ValueError(f"file not found: {path} (written as '{value}')")
    return str(path)


ExistingFile = Annotated[str, AfterValidator(_existing_file)]
"""A path to an existing file; after loading it holds the resolved absolute path."""


class SourcedModel(StrictModel):
    """A top-level file model that remembers which file it came from."""

    _source_file: str = PrivateAttr(default="")

    @property
    def source_file(self) -> str:
        """The path the model was loaded from ('' when built in code)."""
        return self._source_file


class Pose3D(StrictModel):
    """A rigid transform: translation (m) then roll-pitch-yaw (rad, fixed axes x, y, z)."""

    xyz: Vec3 = (0.0, 0.0, 0.0)
    rpy: Vec3 = (0.0, 0.0, 0.0)


class PlanarPose(StrictModel):
    """A pose in the ground plane: position x, y (m) and heading yaw (rad) about +z."""

    position: Vec2 = (0.0, 0.0)
    yaw: float = 0.0
