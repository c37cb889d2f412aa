"""The simulated overhead camera: TinyRenderer images and an ArUco `FeatureSensor`.

`SimCameraFeatureSensor.from_scene(...)` builds the sensor of a scene: the scene's
`camera` block (pose, vertical field of view, resolution, rate) and its features' ArUco
ids, located on the table top raised by the cloth's collision margin (where the cloth
rests). Images are rendered by TinyRenderer (the EGL plugin renders soft bodies black).

Cost: by default only a window around each marker is rendered (see `camera_windows`),
with links outside the window skipped (see `camera_culling`); `full_frame=True` renders
the whole image every time, which gives the same estimates at several times the cost.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

import numpy as np
import pybullet as p

from clothbt.adapters import Clock, FeatureFrame
from clothbt.config import ConfigError, ConfigProblem, SceneConfig
from clothbt.perception import (
    ArucoMarkerDetector,
    MarkerFeatureEstimator,
    MarkerTexture,
    PinholeCamera,
    largest_marker_size,
    make_marker_texture,
)

from ._cloth_mesh import ClothGrid
from .camera_back_side import ClothBackSide
from .camera_culling import LinkCuller
from .camera_projection import projection_matrix, view_matrix
from .camera_windows import MarkerWindows, PixelWindow

if TYPE_CHECKING:
    from ._world import SimWorld

# TinyRenderer samples pixel (col, row) at OpenGL window coordinates (col, height - 1 -
# row), half a pixel off the OpenGL convention: its images are those of the ideal camera
# moved by this many pixels (col, row). Measured: +0.500, -0.500 px over 24 markers at
# 640 x 480 and 1280 x 960 and two texture scales.
TINY_RENDERER_PIXEL_OFFSET = (0.5, -0.5)


class ClothSurface(Protocol):
    """What the camera needs of the simulated cloth (`SimCloth` provides it)."""

    body_id: int
    grid: ClothGrid

    def positions(self) -> np.ndarray:
        """(n, 3) m, world positions in grid order."""
        ...


def tiny_renderer_image_camera(camera: PinholeCamera) -> PinholeCamera:
    """The camera model of the images TinyRenderer renders for `camera`."""
    k = camera.camera_matrix.copy()
    k[0, 2] += TINY_RENDERER_PIXEL_OFFSET[0]
    k[1, 2] += TINY_RENDERER_PIXEL_OFFSET[1]
    return PinholeCamera(
        camera.width,
        camera.height,
        k,
        camera.rotation_world_from_camera,
        camera.position_in_world,
        camera.distortion,
    )


class TinyRendererCamera:
    """Renders `client`'s world as seen by the undistorted `camera`.

    Images are BGR uint8 (OpenCV's order). `pixel_noise_std` (grey levels) adds seeded
    Gaussian noise to every rendered pixel. Pixels outside the rendered windows are
    `background` grey. With a `back_side` (and `cloth_positions()`, the cloth's vertices in
    grid order), parts of the cloth turned over show its plain back (`camera_back_side`).
    """

    def __init__(
        self,
        client: int,
        camera: PinholeCamera,
        *,
        near: float = 0.05,
        far: float = 20.0,
        pixel_noise_std: float = 0.0,
        seed: int = 0,
        background: int = 128,
        never_cull: Sequence[int] = (),
        back_side: ClothBackSide | None = None,
        cloth_positions: Callable[[], np.ndarray] | None = None,
    ):
        if (back_side is None) != (cloth_positions is None):
            raise ValueError("a back side needs the cloth's positions (and the other way)")
        if camera.distortion.size and np.any(camera.distortion != 0.0):
            raise ValueError("TinyRenderer renders undistorted images: use zero distortion")
        if pixel_noise_std < 0:
            raise ValueError(f"pixel_noise_std must be >= 0 (got {pixel_noise_std})")
        self.client = client
        self.camera = camera
        self.image_camera = tiny_renderer_image_camera(camera)
        self._near, self._far = near, far
        self._view = view_matrix(camera)
        self._noise_std = float(pixel_noise_std)
        self._rng = np.random.default_rng(seed)
        self._background = int(background)
        self._culler = LinkCuller(client, camera, never_cull)
        self.back_side = back_side
        self._cloth_positions = cloth_positions
        self._turned_over: np.ndarray | None = None  # cloth positions, when some face away

    def _render(self, window: PixelWindow) -> np.ndarray:
        box = (window.col0, window.row0, window.width, window.height)
        projection = projection_matrix(self.camera, self._near, self._far, box)
        _, _, rgba, depth, _ = p.getCameraImage(
            window.width,
            window.height,
            self._view,
            projection,
            shadow=0,
            renderer=p.ER_TINY_RENDERER,
            flags=p.ER_NO_SEGMENTATION_MASK,
            physicsClientId=self.client,
        )
        pixels = np.asarray(rgba, dtype=np.uint8).reshape(window.height, window.width, 4)
        bgr = np.ascontiguousarray(pixels[:, :, 2::-1])
        if self.back_side is not None and self._turned_over is not None:
            back, back_depth = self.back_side.render(
                self._turned_over, window.width, window.height, self._view, projection
            )
            nearer = back_depth < np.asarray(depth, np.float32).reshape(back_depth.shape)
            bgr[nearer] = back[nearer]
        if self._noise_std > 0.0:
            noise = self._rng.normal(0.0, self._noise_std, bgr.shape)
            bgr = np.clip(bgr + noise, 0, 255).astype(np.uint8)
        return bgr

    def _look_for_turned_over_cloth(self) -> None:
        """Once per image: the back side is drawn only when some triangle faces away."""
        self._turned_over = None
        if self.back_side is None or self._cloth_positions is None:
            return
        positions = self._cloth_positions()
        if self.back_side.faces_away(positions, self.camera.position_in_world):
            self._turned_over = positions

    def close(self) -> None:
        """Release the back side's render-only client (also done when collected)."""
        if self.back_side is not None:
            self.back_side.close()

    def render(self) -> np.ndarray:
        """The full image."""
        self._look_for_turned_over_cloth()
        return self._render(PixelWindow(0, 0, self.camera.width, self.camera.height))

    def render_windows(self, windows: Sequence[PixelWindow]) -> np.ndarray:
        """A full-size image in which only `windows` (disjoint) are rendered."""
        self._look_for_turned_over_cloth()
        image = np.full((self.camera.height, self.camera.width, 3), self._background, np.uint8)
        with self._culler.rendering(windows) as hidden_per_window:
            for window, hidden in zip(windows, hidden_per_window, strict=True):
                self._culler.show_only(hidden)
                image[window.row0 : window.row1, window.col0 : window.col1] = self._render(window)
        return image


class SimCameraFeatureSensor:
    """`FeatureSensor` on rendered images: render, detect ArUco, back-project.

    A new image is taken when `clock` has reached the next capture time (one per
    1 / `rate_hz` s); in between, `features()` returns the last frame, stamped with its
    capture time. `last_image` is the last image taken: with windowed rendering only the
    windows are drawn, so a video of the scene wants `renderer.render()` (the full frame,
    about 15 times the cost) at a lower rate. PyBullet hands soft-body meshes to the
    renderer at a physics step: the world must have been stepped once before the first
    frame, or the cloth is missing from it.
    """

    def __init__(
        self,
        renderer: TinyRendererCamera,
        estimator: MarkerFeatureEstimator,
        clock: Clock,
        rate_hz: float,
        *,
        cloth: ClothSurface | None = None,
        windows: MarkerWindows | None = None,
        texture: MarkerTexture | None = None,
    ):
        if rate_hz <= 0:
            raise ValueError(f"rate_hz must be > 0 (got {rate_hz})")
        if (cloth is None) != (windows is None):
            raise ValueError("windowed rendering needs both `cloth` and `windows`")
        self.renderer = renderer
        self.estimator = estimator
        self._clock = clock
        self._period = 1.0 / rate_hz  # s
        self.cloth = cloth
        self._windows = windows
        self.texture = texture  # the cloth's marker texture, when known
        self._due = 0.0  # s, clock time of the next capture
        self._frame: FeatureFrame | None = None
        self.last_image: np.ndarray | None = None

    @classmethod
    def from_scene(
        cls,
        scene: SceneConfig,
        client: int,
        cloth: ClothSurface,
        clock: Clock,
        texture: MarkerTexture,
        *,
        pixel_noise_std: float = 0.0,
        seed: int | None = None,
        full_frame: bool = False,
        dictionary: str = "DICT_4X4_50",
    ) -> SimCameraFeatureSensor:
        """The camera of `scene`, looking at `cloth` (textured with `texture`).

        `seed` defaults to the scene's seed.
        """
        block = scene.camera
        camera = PinholeCamera.from_fov(
            block.resolution[0],
            block.resolution[1],
            block.fov_deg,
            block.position,
            block.look_at,
            block.up,
        )
        renderer = TinyRendererCamera(
            client,
            camera,
            pixel_noise_std=pixel_noise_std,
            seed=scene.seed if seed is None else seed,
            never_cull=(cloth.body_id,),
            back_side=ClothBackSide(cloth.grid, plain_colour(texture.image)),
            cloth_positions=cloth.positions,
        )
        plane_height = scene.table.height + scene.cloth.physics.collision_margin
        estimator = MarkerFeatureEstimator(
            renderer.image_camera,
            {f.id: f.marker for f in scene.features},
            plane_height,
            detector=ArucoMarkerDetector(dictionary),
            marker_size_m=texture.marker_size_m,
        )
        windows = None if full_frame else marker_windows(cloth.grid, texture, scene)
        return cls(
            renderer,
            estimator,
            clock,
            block.rate_hz,
            cloth=None if full_frame else cloth,
            windows=windows,
            texture=texture,
        )

    @classmethod
    def from_world(
        cls,
        world: SimWorld,
        scene: SceneConfig | None = None,
        *,
        marker_size_m: float | None = None,
        pixel_noise_std: float = 0.0,
        seed: int | None = None,
        full_frame: bool = False,
        texture_path: str | Path | None = None,
    ) -> SimCameraFeatureSensor:
        """The camera of `scene` (default: the world's) looking at `world`. Textures the
        cloth with the scene's markers (`marker_size_m` m wide; default: the largest that
        fits, at most 6 cm), saved to `texture_path` if given. `seed` defaults to the
        world's seed."""
        scene = world.scene_config if scene is None else scene
        if scene.cloth.texture is not None:
            problem = ConfigProblem(
                "cloth.texture",
                "the camera feature sensor draws the cloth's ArUco texture from `features`; "
                "remove cloth.texture (or use ground-truth features)",
            )
            raise ConfigError(scene.source_file or "scene", [problem])
        with tempfile.TemporaryDirectory() as folder:
            path = Path(texture_path) if texture_path is not None else Path(folder) / "cloth.png"
            texture = write_scene_marker_texture(scene, path, marker_size_m=marker_size_m)
            world.apply_cloth_texture(path)
        cloth = _WorldCloth(world)
        return cls.from_scene(
            scene,
            world.client,
            cloth,
            world.clock,
            texture,
            pixel_noise_std=pixel_noise_std,
            seed=world.seed if seed is None else seed,
            full_frame=full_frame,
        )

    def capture(self) -> np.ndarray:
        """Render an image now (windows around the markers, or the full frame)."""
        if self._windows is None or self.cloth is None:
            return self.renderer.render()
        windows = self._windows.windows(self.cloth.positions(), self.renderer.camera)
        return self.renderer.render_windows(windows)

    def features(self) -> FeatureFrame:
        now = self._clock.now()
        if self._frame is None or now >= self._due - 1e-9:
            self.last_image = self.capture()
            estimate = self.estimator.estimate(self.last_image, now)
            self._frame = FeatureFrame(
                estimate.ids, estimate.xyz, estimate.visible, estimate.timestamp
            )
            # keep a fixed cadence; after a pause, restart it from now
            self._due = self._due + self._period
            if self._due <= now + 1e-9:
                self._due = now + self._period
        return self._frame


def build_scene_camera_sensor(
    world: SimWorld,
    scene: SceneConfig | None = None,
    *,
    seed: int | None = None,
    pixel_noise_std: float = 0.0,
    full_frame: bool = False,
    marker_size_m: float | None = None,
) -> SimCameraFeatureSensor:
    """The runner's camera `FeatureSensor`: `SimCameraFeatureSensor.from_world`."""
    return SimCameraFeatureSensor.from_world(
        world, scene, seed=seed, pixel_noise_std=pixel_noise_std, full_frame=full_frame,
        marker_size_m=marker_size_m,
    )  # fmt: skip


def build_scene_renderer(world: SimWorld, scene: SceneConfig | None = None) -> TinyRendererCamera:
    """Full-frame renderer of the scene's camera (videos; about 110 ms per 640 x 480 frame
    with the robot in view). The cloth shows markers once a camera sensor textured it."""
    block = (world.scene_config if scene is None else scene).camera
    camera = PinholeCamera.from_fov(
        block.resolution[0], block.resolution[1], block.fov_deg, block.position,
        block.look_at, block.up,
    )  # fmt: skip
    return TinyRendererCamera(
        world.client, camera, back_side=ClothBackSide(world.cloth_grid),
        cloth_positions=world.cloth_vertices,
    )  # fmt: skip


def plain_colour(texture_rgb: np.ndarray) -> tuple[int, int, int]:
    """RGB of a cloth texture's dominant colour (the cloth around its markers)."""
    median = np.median(np.asarray(texture_rgb).reshape(-1, 3), axis=0)
    return (int(median[0]), int(median[1]), int(median[2]))


def marker_windows(grid: ClothGrid, texture: MarkerTexture, scene: SceneConfig) -> MarkerWindows:
    """Windows around the scene's markers as drawn in `texture`."""
    size_x, size_y = scene.cloth.size
    side = texture.marker_size_m + 2.0 * texture.quiet_zone_m  # m, with the white margin
    extent = (side / size_x, side / size_y)
    wanted = {f.marker for f in scene.features}
    centres = {m: uv for m, uv in texture.marker_centres_uv.items() if m in wanted}
    return MarkerWindows(grid, centres, extent)


class _WorldCloth:
    """`ClothSurface` of a `SimWorld`: positions as of its last step."""

    def __init__(self, world: SimWorld):
        self._world = world
        self.body_id = world.cloth_id
        self.grid = world.cloth_grid

    def positions(self) -> np.ndarray:
        return self._world.cloth_vertices()


def write_scene_marker_texture(
    scene: SceneConfig,
    path: str | Path | None,
    *,
    marker_size_m: float | None = None,
    pixels_per_metre: float = 1000.0,
    dictionary: str = "DICT_4X4_50",
) -> MarkerTexture:
    """The cloth texture of `scene`: each feature's marker at its uv, saved as PNG (if
    `path`). `marker_size_m` defaults to the largest that fits, at most 6 cm."""
    markers = {f.marker: f.uv for f in scene.features}
    if marker_size_m is None:
        marker_size_m = largest_marker_size(markers, scene.cloth.size, dictionary=dictionary)
    return make_marker_texture(
        markers,
        scene.cloth.size,
        marker_size_m=marker_size_m,
        pixels_per_metre=pixels_per_metre,
        dictionary=dictionary,
        path=path,
    )
