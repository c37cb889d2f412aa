"""The cloth's triangle grid: vertex layout, uv, edges, and its .obj file.

Vertex (i, j), i along the cloth x (0..nx-1) and j along y (0..ny-1), has index
``j * nx + i`` and uv ``(i / (nx - 1), j / (ny - 1))``: exactly one uv per vertex, so a
texture maps without seams (row ``(1 - v) * H`` of the image). Positions are in the cloth
frame: origin at the cloth centre, z up.

Triangulation (`TRIANGULATIONS`): "diagonal" splits every cell along its (i, j)-(i+1, j+1)
diagonal; "diamond" splits each cell along the diagonal square to the direction of the
cloth's centre, so that near every corner the lines i +- j = const across the corner run
along triangle edges: a corner folded over along such a line folds without stretching a
spring, and stays folded (across the triangles, the springs push the flap back open).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

TRIANGULATIONS = ("diagonal", "diamond")


@dataclass(frozen=True)
class ClothGrid:
    nx: int
    ny: int
    size_x: float  # m
    size_y: float  # m
    triangulation: str = "diagonal"

    def __post_init__(self) -> None:
        if self.triangulation not in TRIANGULATIONS:
            raise ValueError(
                f"triangulation must be one of {', '.join(TRIANGULATIONS)} "
                f"(got {self.triangulation!r})"
            )

    @property
    def vertex_count(self) -> int:
        return self.nx * self.ny

    @property
    def spacing(self) -> tuple[float, float]:
        """m between neighbouring vertices along x and y."""
        return self.size_x / (self.nx - 1), self.size_y / (self.ny - 1)

    @cached_property
    def uv(self) -> np.ndarray:
        """(n, 2) uv of every vertex."""
        i, j = np.meshgrid(np.arange(self.nx), np.arange(self.ny))
        return np.column_stack([i.ravel() / (self.nx - 1), j.ravel() / (self.ny - 1)])

    @cached_property
    def rest_positions_in_cloth(self) -> np.ndarray:
        """(n, 3) m, flat cloth in its own frame."""
        xy = (self.uv - 0.5) * np.array([self.size_x, self.size_y])
        return np.column_stack([xy, np.zeros(len(xy))])

    @cached_property
    def triangles(self) -> np.ndarray:
        """(m, 3) vertex indices, counter-clockwise seen from +z."""
        i, j = np.meshgrid(np.arange(self.nx - 1), np.arange(self.ny - 1))
        a = (j * self.nx + i).ravel()
        b, c, d = a + 1, a + self.nx, a + self.nx + 1
        rising = np.ones(a.shape, dtype=bool)
        if self.triangulation == "diamond":
            # cells whose centre is below-left or above-right of the cloth's centre are
            # split along the falling diagonal (i+1, j)-(i, j+1)
            left = (i.ravel() + 0.5) < 0.5 * (self.nx - 1)
            below = (j.ravel() + 0.5) < 0.5 * (self.ny - 1)
            rising = left != below
        first = np.where(rising[:, None], np.column_stack([a, b, d]), np.column_stack([a, b, c]))
        second = np.where(rising[:, None], np.column_stack([a, d, c]), np.column_stack([b, d, c]))
        return np.concatenate([first, second])

    @cached_property
    def edges(self) -> np.ndarray:
        """(e, 2) unique vertex pairs joined by a triangle side (structural + shear)."""
        t = self.triangles
        pairs = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
        return np.unique(np.sort(pairs, axis=1), axis=0)

    @cached_property
    def edge_rest_lengths(self) -> np.ndarray:
        """(e,) m."""
        p = self.rest_positions_in_cloth
        return np.linalg.norm(p[self.edges[:, 0]] - p[self.edges[:, 1]], axis=1)

    def index(self, i: int, j: int) -> int:
        return j * self.nx + i

    def nearest_vertex(self, uv: tuple[float, float]) -> int:
        i = round(float(np.clip(uv[0], 0.0, 1.0)) * (self.nx - 1))
        j = round(float(np.clip(uv[1], 0.0, 1.0)) * (self.ny - 1))
        return self.index(i, j)

    def bilinear(self, uv: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
        """The 4 vertex indices around `uv` and their bilinear weights (sum 1)."""
        fx = float(np.clip(uv[0], 0.0, 1.0)) * (self.nx - 1)
        fy = float(np.clip(uv[1], 0.0, 1.0)) * (self.ny - 1)
        i0, j0 = min(int(fx), self.nx - 2), min(int(fy), self.ny - 2)
        tx, ty = fx - i0, fy - j0
        idx = np.array(
            [self.index(i0, j0), self.index(i0 + 1, j0), self.index(i0, j0 + 1),
             self.index(i0 + 1, j0 + 1)]
        )  # fmt: skip
        w = np.array([(1 - tx) * (1 - ty), tx * (1 - ty), (1 - tx) * ty, tx * ty])
        return idx, w

    def obj_text(self, back_side: bool = False) -> str:
        """The grid as a Wavefront .obj; `back_side` reverses every triangle's winding
        (its faces look down when the cloth lies flat)."""
        lines = [
            f"# clothbt cloth grid {self.nx} x {self.ny}, {self.size_x} x {self.size_y} m, "
            f"{self.triangulation} triangles"
        ]
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in self.rest_positions_in_cloth]
        lines += [f"vt {u:.6f} {v:.6f}" for u, v in self.uv]
        triangles = self.triangles[:, ::-1] if back_side else self.triangles
        lines += [f"f {a}/{a} {b}/{b} {c}/{c}" for a, b, c in triangles + 1]
        return "\n".join(lines) + "\n"

    def write_obj(self, cache_dir: Path | None = None, back_side: bool = False) -> Path:
        """Write the .obj once per grid into the cache folder and return its path."""
        text = self.obj_text(back_side)
        digest = hashlib.sha1(text.encode()).hexdigest()[:12]
        folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
        folder.mkdir(parents=True, exist_ok=True)
        side = "_back" if back_side else ""
        path = folder / f"cloth_{self.nx}x{self.ny}{side}_{digest}.obj"
        if not path.is_file():
            # write-then-rename: parallel runs never read a half-written file
            fd, tmp = tempfile.mkstemp(dir=folder, suffix=".obj.tmp")
            with os.fdopen(fd, "w") as handle:
                handle.write(text)
            os.replace(tmp, path)
        return path


def default_cache_dir() -> Path:
    """$CLOTHBT_CACHE, else ~/.cache/clothbt/meshes."""
    env = os.environ.get("CLOTHBT_CACHE")
    if env:
        return Path(env) / "meshes"
    return Path.home() / ".cache" / "clothbt" / "meshes"
