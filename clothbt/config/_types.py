"""Building blocks shared by the robot and scene models: strict base, vectors, file paths."""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path
from typing import Annotated

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, PrivateAttr, ValidationInfo

PYBULLET_DATA_PREFIX = "pybullet_data/"

# Every number in a robot or scene file is finite (no .nan, no .inf) and within a range the
# JSON schema states: a value outside it is a typo, and some would hang or exhaust a run.
MAX_COORDINATE_M = 100.0  # |x|, |y|, |z| of a position in the world or a robot frame
MAX_ANGLE_RAD = 10.0  # |angle| of a yaw, roll, pitch or joint (a bit over 1.5 turns)
MAX_EXTENT_M = 20.0  # a table, a cloth, a footprint
MAX_NAME_CHARS = 200
MAX_PATH_CHARS = 1024
MAX_PATH_PART_CHARS = 255

PositiveFloat = Annotated[float, Field(gt=0.0)]
NonNegativeFloat = Annotated[float, Field(ge=0.0)]
Coordinate = Annotated[float, Field(ge=-MAX_COORDINATE_M, le=MAX_COORDINATE_M)]
Angle = Annotated[float, Field(ge=-MAX_ANGLE_RAD, le=MAX_ANGLE_RAD)]
Extent = Annotated[float, Field(gt=0.0, le=MAX_EXTENT_M)]
Friction = Annotated[float, Field(ge=0.0, le=10.0)]
Duration = Annotated[float, Field(gt=0.0, le=600.0)]  # s, a motion or a wait
Name = Annotated[str, Field(min_length=1, max_length=MAX_NAME_CHARS)]
Vec2 = tuple[Coordinate, Coordinate]
Vec3 = tuple[Coordinate, Coordinate, Coordinate]
PositiveVec2 = tuple[Extent, Extent]


class StrictModel(BaseModel):
    """Unknown keys are errors; models are immutable once loaded."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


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
    if len(value) > MAX_PATH_CHARS:
        raise ValueError(f"a path of {len(value)} characters (at most {MAX_PATH_CHARS})")
    longest = max((len(part) for part in value.replace("\\", "/").split("/")), default=0)
    if longest > MAX_PATH_PART_CHARS:
        raise ValueError(f"a file or folder name of {longest} characters in the path (at most "
                         f"{MAX_PATH_PART_CHARS})")  # fmt: skip
    base_dir = (info.context or {}).get("base_dir")
    try:
        path = resolve_path(value, Path(base_dir) if base_dir is not None else None)
        found = path.is_file()
    except (OSError, RuntimeError) as exc:  # RuntimeError: a symlink loop on Python < 3.13
        raise ValueError(f"cannot use the path '{value}': {exc}") from None
    if not found:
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
    rpy: tuple[Angle, Angle, Angle] = (0.0, 0.0, 0.0)


class PlanarPose(StrictModel):
    """A pose in the ground plane: position x, y (m) and heading yaw (rad) about +z."""

    position: Vec2 = (0.0, 0.0)
    yaw: Angle = 0.0
