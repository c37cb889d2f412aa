"""Linear MPC of the mobile base around the table, solved with OSQP.

Model: the base pose s = (x, y, yaw) in the world integrates a world-frame velocity command
u = (vx, vy, wz): s_{k+1} = s_k + dt u_k (a legged or holonomic base under its own velocity
controller). Horizon: N = 10 steps of dt = 0.1 s, i.e. the paper's 1 s; the problem is re-solved
every control period (0.01 s, the paper's 100 Hz) and only u_0 is applied.

    minimise  sum_k |p_k - r_k|^2_Q + w_yaw (yaw_k - yaw_ref_k)^2   (terminal step weighted more)
              + sum_k |u_k|^2_R + |u_k - u_{k-1}|^2_Rd
    s.t.      s_0 = measured pose, dynamics,
              |(vx, vy)| <= v_max (inscribed octagon), |wz| <= w_max,
              |u_0 - u_prev| <= a_max * control_period, |u_k - u_{k-1}| <= a_max * dt,
              keep-out: n_k . p_k >= d_k for k = 1..N,
              workspace box on p_k.

Keep-out linearisation: the region outside the grown table rectangle is not convex. For each
step, the side of the rectangle that the previous solution's predicted point (first solve: the
current position) is most outside of gives one half-plane, a convex inner approximation. The
previous prediction satisfied its own constraints, so it lies outside the rectangle and the new
half-planes contain it: the linearisation keeps a feasible plan feasible as the base rounds a
corner, and the corner itself is rounded by the waypoints. A base inside the region (a start
or a push inside it) only bounds the steps to no deeper than it is now: the reference leads
out (`MpcResult.keep_out_violation` > 0 meanwhile), and demanding "fully out at step 1" would
be unsatisfiable. Each keep-out row also has a slack with a stiff quadratic penalty: it stays
~0 (well inside `solver_buffer`) whenever the hard constraint is satisfiable, and a
disturbance that the limits cannot absorb (moving inwards) gives a plan that returns as fast
as possible instead of an infeasible QP. An active slack makes OSQP slow (thousands of
iterations, up to not converging), hence the depth bound above.

Reference (`_path_reference`): a carrot that runs along the waypoint path (start ->
waypoints -> goal) from the current position at `cruise_speed`, clipped at the goal; yaw
turns towards the goal yaw at `cruise_yaw_rate`. A waypoint is dropped once the path beyond
it is in direct view or the base is past it (else the carrot would first run back to it and
the plan deadlocks: see that module).

Bases that cannot strafe freely (a legged trunk's lateral limit, a wheeled base's zero):
`max_lateral_speed` bounds the base-frame lateral velocity -sin(yaw_k) vx + cos(yaw_k) vy,
with yaw_k taken from the previous prediction (exact for the applied u_0, whose yaw is the
measured one). With `heading_follows_path` the yaw reference is the path direction, and a
final straight segment of `approach_distance` along the goal heading is added, so a
differential-drive base arrives facing the goal yaw (on it, the yaw reference points at the
goal until the base is there, then turns to the goal yaw).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._errors import UnreachableGoalError
from .._planar import wrap_angle
from .._qp import FixedPatternQp, SolveStatus
from ._path_reference import CarrotSettings, PathReference
from .keep_out import BaseKeepOut, Workspace
from .waypoints import plan_waypoints_around_table, segment_enters_rectangle

_OCTAGON_SIDES = 8


@dataclass(frozen=True)
class BaseMpcSettings:
    dt: float = 0.1  # s, MPC step
    horizon_steps: int = 10  # N; horizon = N dt = 1 s
    control_period: float = 0.01  # s, how long u_0 is applied before the next solve
    max_speed: float = 0.4  # m/s, planar speed |(vx, vy)|
    max_yaw_rate: float = 0.8  # rad/s
    max_acceleration: float = 0.8  # m/s^2, per axis
    max_yaw_acceleration: float = 1.5  # rad/s^2
    max_lateral_speed: float | None = None  # m/s sideways in the base frame; None: holonomic
    heading_follows_path: bool = False  # yaw reference along the path (non-holonomic bases)
    approach_distance: float = 0.4  # m, straight final approach when heading follows the path
    cruise_speed: float = 0.3  # m/s, speed of the reference carrot along the path
    cruise_yaw_rate: float = 0.6  # rad/s
    position_weight: float = 10.0  # 1/m^2
    yaw_weight: float = 2.0  # 1/rad^2
    terminal_weight_factor: float = 5.0  # final-step multiplier of the position/yaw weights
    velocity_weight: float = 0.05  # s^2/m^2
    acceleration_weight: float = 0.5  # velocity change weight, s^2/m^2
    waypoint_clearance: float = 0.1  # m, corner waypoints beyond the keep-out rectangle
    solver_buffer: float = 2e-3  # m, keep-out planes pushed out to absorb solver tolerance
    # 1/m^2, penalty on keep-out violation. Quadratic only: a large linear (exact) penalty
    # would inflate OSQP's relative tolerance on the whole solution. At 1e5 a satisfiable
    # constraint is violated by at most multiplier / 2e5 (~1e-4 m), inside solver_buffer;
    # 1e6 already makes OSQP converge poorly (badly scaled KKT system).
    keep_out_slack_weight: float = 1e5
    goal_position_tolerance: float = 0.01  # m
    goal_yaw_tolerance: float = math.radians(1.0)  # rad
    goal_speed_tolerance: float = 0.02  # m/s


@dataclass(frozen=True)
class MpcResult:
    """`velocity` is the command (vx, vy, wz) in the world (m/s, m/s, rad/s) for the next
    control period; when the solve failed (`ok` False) it is a braking command (the previous
    velocity reduced by the acceleration limit), never the failed solution."""

    velocity: np.ndarray
    status: SolveStatus
    predicted_poses: np.ndarray  # (N+1, 3) x, y (m), yaw (rad, unwrapped)
    predicted_velocities: np.ndarray  # (N, 3)
    reference: np.ndarray  # (N, 3)
    goal_reached: bool
    iterations: int
    # m, how deep the plan's deepest predicted point is inside the keep-out region (0 normally;
    # > 0 while a base that started or was pushed inside is led out)
    keep_out_violation: float = 0.0

    @property
    def ok(self) -> bool:
        return self.status.ok

    def velocity_in_base(self, yaw: float) -> np.ndarray:
        """The command in the base frame (forward, left, yaw rate) for a base at `yaw`."""
        c, s = math.cos(yaw), math.sin(yaw)
        vx, vy, wz = self.velocity
        return np.array([c * vx + s * vy, -s * vx + c * vy, wz])


class BaseMpc:
    """Plans and tracks the base from its pose to a standing pose beside the table."""

    def __init__(
        self,
        keep_out: BaseKeepOut,
        settings: BaseMpcSettings | None = None,
        workspace: Workspace | None = None,
    ) -> None:
        self.keep_out = keep_out
        self.settings = s = settings or BaseMpcSettings()
        self.workspace = workspace
        n_steps = s.horizon_steps
        self._n_state = 3 * (n_steps + 1)
        self._n_input = 3 * n_steps
        # Variables: states, inputs, one keep-out slack per step (m, >= 0).
        self._n = n = self._n_state + self._n_input + n_steps
        self._plan: PathReference | None = None
        self._previous_positions: np.ndarray | None = None
        self._previous_yaws: np.ndarray | None = None
        self._octagon = np.array(
            [
                [math.cos(a), math.sin(a)]
                for a in 2.0 * math.pi * np.arange(_OCTAGON_SIDES) / _OCTAGON_SIDES
            ]
        )
        self._build_static(n)

    # -------------------------------------------------------------------- problem layout
    def _x(self, k: int) -> int:
        return 3 * k

    def _u(self, k: int) -> int:
        return self._n_state + 3 * k

    def _slack(self, k: int) -> int:
        """Slack of the keep-out row of state k (k = 1..N)."""
        return self._n_state + self._n_input + k - 1

    def _build_static(self, n: int) -> None:
        s, n_steps = self.settings, self.settings.horizon_steps
        a_blocks: list[np.ndarray] = []  # one dense row of A per constraint
        lower: list[float] = []
        upper: list[float] = []

        def add(coefficients: np.ndarray, lo: float, hi: float) -> int:
            a_blocks.append(coefficients)
            lower.append(lo)
            upper.append(hi)
            return len(a_blocks) - 1

        self._row_initial = []
        for i in range(3):
            c = np.zeros(n)
            c[self._x(0) + i] = 1.0
            self._row_initial.append(add(c, 0.0, 0.0))
        for k in range(n_steps):
            for i in range(3):
                c = np.zeros(n)
                c[self._x(k + 1) + i], c[self._x(k) + i], c[self._u(k) + i] = 1.0, -1.0, -s.dt
                add(c, 0.0, 0.0)
        speed_face = s.max_speed * math.cos(math.pi / _OCTAGON_SIDES)
        for k in range(n_steps):
            for direction in self._octagon:
                c = np.zeros(n)
                c[self._u(k) : self._u(k) + 2] = direction
                add(c, -np.inf, speed_face)
            c = np.zeros(n)
            c[self._u(k) + 2] = 1.0
            add(c, -s.max_yaw_rate, s.max_yaw_rate)
        self._row_first_acceleration = []
        for k in range(n_steps):
            for i in range(3):
                c = np.zeros(n)
                c[self._u(k) + i] = 1.0
                limit = (s.max_acceleration if i < 2 else s.max_yaw_acceleration) * s.dt
                if k == 0:
                    self._row_first_acceleration.append(add(c, 0.0, 0.0))  # set per solve
                else:
                    c[self._u(k - 1) + i] = -1.0
                    add(c, -limit, limit)
        row_lateral: list[int] = []
        if s.max_lateral_speed is not None:
            for k in range(n_steps):
                c = np.zeros(n)
                c[self._u(k) : self._u(k) + 2] = 1.0  # pattern; (-sin, cos) of yaw_k per solve
                row_lateral.append(add(c, -s.max_lateral_speed, s.max_lateral_speed))
        row_keep_out: list[int] = []
        for k in range(1, n_steps + 1):
            c = np.zeros(n)
            c[self._x(k) : self._x(k) + 2] = 1.0  # pattern; values set per solve
            c[self._slack(k)] = 1.0
            row_keep_out.append(add(c, -np.inf, np.inf))
        for k in range(1, n_steps + 1):
            c = np.zeros(n)
            c[self._slack(k)] = 1.0
            add(c, 0.0, np.inf)
        ws, inset = self.workspace, self.keep_out.footprint_radius
        for k in range(1, n_steps + 1):
            for i in range(2):
                c = np.zeros(n)
                c[self._x(k) + i] = 1.0
                if ws is None:
                    add(c, -np.inf, np.inf)
                else:
                    lo, hi = (ws.x_min, ws.x_max) if i == 0 else (ws.y_min, ws.y_max)
                    add(c, lo + inset, hi - inset)
        self._row_keep_out = np.array(row_keep_out)
        self._row_lateral = np.array(row_lateral, dtype=np.intp)
        self._lateral_columns = np.array([[self._u(k), self._u(k) + 1] for k in range(n_steps)])
        self._keep_out_columns = np.array(
            [[self._x(k), self._x(k) + 1] for k in range(1, n_steps + 1)]
        )
        inward, offsets = self.keep_out.table.edge_half_planes(
            self.keep_out.margin + s.solver_buffer
        )
        # Outside side i  <=>  -inward_i . p >= offsets_i.
        self._outward_normals, self._outward_offsets = -inward, offsets
        self._a = np.array(a_blocks)
        self._a_mask = self._a != 0.0
        self._lower = np.array(lower)
        self._upper = np.array(upper)
        self._p, self._state_weights = self._cost_matrix(n)
        self._qp = FixedPatternQp(
            self._p != 0.0, self._a_mask, eps_abs=1e-5, eps_rel=1e-5, max_iter=8000
        )

    def _cost_matrix(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        s, n_steps = self.settings, self.settings.horizon_steps
        p = np.zeros((n, n))
        weights = np.zeros((n_steps + 1, 3))
        for k in range(1, n_steps + 1):
            factor = s.terminal_weight_factor if k == n_steps else 1.0
            weights[k] = factor * np.array([s.position_weight, s.position_weight, s.yaw_weight])
            p[self._x(k) : self._x(k) + 3, self._x(k) : self._x(k) + 3] += np.diag(weights[k])
        for k in range(n_steps):
            uk = slice(self._u(k), self._u(k) + 3)
            p[uk, uk] += np.eye(3) * (s.velocity_weight + s.acceleration_weight)
            if k > 0:
                up = slice(self._u(k - 1), self._u(k - 1) + 3)
                p[up, up] += np.eye(3) * s.acceleration_weight
                p[uk, up] -= np.eye(3) * s.acceleration_weight
                p[up, uk] -= np.eye(3) * s.acceleration_weight
        for k in range(1, n_steps + 1):
            p[self._slack(k), self._slack(k)] = s.keep_out_slack_weight
        return 2.0 * p, weights

    # ------------------------------------------------------------------------- planning
    def set_goal(
        self,
        start_pose: np.ndarray,
        goal_pose: np.ndarray,
        waypoints: list[np.ndarray] | None = None,
    ) -> list[np.ndarray]:
        """Plan from the base pose to `goal_pose` (x m, y m, yaw rad); returns the waypoints
        (world xy) used, computed around the table unless given. Raises UnreachableGoalError
        when the goal or a waypoint is inside the keep-out region or outside the workspace, or
        no way around the table exists. A start inside the keep-out region is accepted: the
        first waypoint then leads straight out (the plan reports `keep_out_violation` until
        the base is out).
        """
        start = np.asarray(start_pose, dtype=float)
        goal = np.asarray(goal_pose, dtype=float)
        self._check_standing_point(goal[:2], "goal")
        # A start inside the keep-out region (pushed there, or a footprint model more
        # conservative than the scene's) is allowed: the path first leaves it straight out.
        escape = self._escape_point(start[:2])
        origin = start[:2] if escape is None else escape
        if escape is not None:
            self._check_standing_point(escape, "way out of the keep-out region")
        elif self.workspace is not None and not self.workspace.contains(
            start[:2], self.keep_out.footprint_radius
        ):
            self._check_standing_point(start[:2], "start pose")
        if waypoints is None:
            path = plan_waypoints_around_table(
                origin, goal[:2], self.keep_out, self.settings.waypoint_clearance, self.workspace
            )
        else:
            path = [np.asarray(w, dtype=float)[:2] for w in waypoints]
            for i, w in enumerate(path):
                self._check_standing_point(w, f"waypoint {i}")
        approach = None
        if self.settings.heading_follows_path:
            approach = goal[:2] - self.settings.approach_distance * np.array(
                [math.cos(goal[2]), math.sin(goal[2])]
            )
            self._check_standing_point(approach, "approach point before the goal")
            if segment_enters_rectangle(approach, goal[:2], self.keep_out, -1e-6):
                raise UnreachableGoalError(
                    f"the straight final approach to goal {np.round(goal, 3).tolist()} crosses "
                    "the keep-out region: turn the goal yaw to face the table"
                )
            if waypoints is None and escape is None and self._short_hop(start, goal):
                # A stop beside the one the base stands at: straight at it, turning in place
                # at both ends. Routed through the approach point (up to approach_distance
                # back), the base got there sideways and the plan stopped short of it: a fixed
                # point (a stop 5 cm along the table's side, normal-s10 with the Husky).
                approach, path = None, []
            elif waypoints is None:
                # Route to the approach point, then straight in.
                path = plan_waypoints_around_table(
                    origin,
                    approach,
                    self.keep_out,
                    self.settings.waypoint_clearance,
                    self.workspace,
                )
        if escape is not None:
            path = [escape, *path]
        s = self.settings
        carrot = CarrotSettings(
            dt=s.dt,
            horizon_steps=s.horizon_steps,
            cruise_speed=s.cruise_speed,
            cruise_yaw_rate=s.cruise_yaw_rate,
            waypoint_clearance=s.waypoint_clearance,
            heading_follows_path=s.heading_follows_path,
            approach_distance=s.approach_distance,
            arrival_radius=0.5 * s.goal_position_tolerance,
        )
        self._plan = PathReference(carrot, self.keep_out, start[:2], goal, path, approach,
                                   straight_in=self.settings.heading_follows_path and
                                   approach is None)  # fmt: skip
        self._previous_positions = None
        self._previous_yaws = None
        return list(path)

    def _escape_point(self, point_xy: np.ndarray) -> np.ndarray | None:
        """For a point inside the (sharp) grown rectangle, the nearest point half a waypoint
        clearance outside it, straight out through the side it is closest to; else None."""
        normal, offset = self.keep_out.outward_half_plane(point_xy, self.settings.solver_buffer)
        depth = offset - float(normal @ point_xy)  # m to get out through that side
        if depth <= 0.0:
            return None
        return point_xy + (depth + 0.5 * self.settings.waypoint_clearance) * normal

    def _short_hop(self, start: np.ndarray, goal: np.ndarray) -> bool:
        """The goal within `approach_distance` of the start (m), the straight way clear."""
        near = float(np.linalg.norm(goal[:2] - start[:2])) <= self.settings.approach_distance
        return near and not segment_enters_rectangle(start[:2], goal[:2], self.keep_out, -1e-6)

    def _check_standing_point(self, point_xy: np.ndarray, what: str) -> None:
        clearance = float(self.keep_out.clearance(point_xy))
        if clearance < -1e-6:  # on the boundary (to rounding) is allowed
            raise UnreachableGoalError(
                f"{what} {np.round(point_xy, 3).tolist()} is {-clearance:.3f} m inside the "
                f"keep-out region: the base centre must be at least "
                f"{self.keep_out.margin:.3f} m (safe_distance {self.keep_out.safe_distance} + "
                f"footprint radius {self.keep_out.footprint_radius}) from the table"
            )
        if self.workspace is not None and not self.workspace.contains(
            point_xy, self.keep_out.footprint_radius
        ):
            raise UnreachableGoalError(
                f"{what} {np.round(point_xy, 3).tolist()} puts the base footprint outside the "
                f"workspace {self.workspace}"
            )

    @property
    def waypoints(self) -> list[np.ndarray]:
        """Waypoints still ahead (world xy, m)."""
        return [] if self._plan is None else list(self._plan.waypoints)

    # ---------------------------------------------------------------------------- solve
    def solve(self, pose: np.ndarray, velocity: np.ndarray) -> MpcResult:
        """One MPC step from the measured base pose (x, y, yaw) and current world velocity."""
        if self._plan is None:
            raise UnreachableGoalError("BaseMpc.solve called before set_goal")
        s, n_steps = self.settings, self.settings.horizon_steps
        pose = np.asarray(pose, dtype=float)
        velocity = np.asarray(velocity, dtype=float)
        reference = self._plan.reference(pose)
        lower, upper, a = self._lower, self._upper, self._a
        lower[self._row_initial] = pose
        upper[self._row_initial] = pose
        step = np.array([s.max_acceleration, s.max_acceleration, s.max_yaw_acceleration])
        lower[self._row_first_acceleration] = velocity - step * s.control_period
        upper[self._row_first_acceleration] = velocity + step * s.control_period
        # Without a previous plan, linearise at the current position: standing still is then
        # consistent with every half-plane (the reference may lie beyond another side).
        linearisation = (
            np.tile(pose[:2], (n_steps, 1))
            if self._previous_positions is None
            else self._previous_positions
        )
        # Per step, the side the linearisation point is most outside of (see module doc).
        beyond = linearisation @ self._outward_normals.T - self._outward_offsets  # (N, 4) m
        side = np.argmax(beyond, axis=1)
        normals = self._outward_normals[side]
        a[self._row_keep_out[:, None], self._keep_out_columns] = normals
        offsets = self._outward_offsets[side]
        beyond_now = self._outward_normals @ pose[:2] - self._outward_offsets  # (4,) m
        if beyond_now.max() < -s.solver_buffer:
            # Inside the grown rectangle (a start or a push inside): no step deeper than the
            # base is now, rather than fully out at once; satisfiable, so the slack and its
            # ill-conditioned penalty stay inactive while the reference leads out. Only
            # clearly inside (by solver_buffer), so a base held on the planes cannot creep in
            # by solver tolerances.
            lower[self._row_keep_out] = np.minimum(offsets, normals @ pose[:2])
        else:
            lower[self._row_keep_out] = offsets
        if len(self._row_lateral):
            yaws = (
                np.full(n_steps, pose[2])
                if self._previous_yaws is None
                else self._previous_yaws.copy()
            )
            yaws[0] = pose[2]
            a[self._row_lateral[:, None], self._lateral_columns] = np.stack(
                [-np.sin(yaws), np.cos(yaws)], axis=1
            )
        grad = np.zeros(self._n)
        for k in range(1, n_steps + 1):
            grad[self._x(k) : self._x(k) + 3] = -2.0 * self._state_weights[k] * reference[k - 1]
        grad[self._u(0) : self._u(0) + 3] -= 2.0 * s.acceleration_weight * velocity
        solution = self._qp.solve(self._p, grad, a, lower, upper)
        if solution.status.ok:
            z = solution.x
            poses = z[: self._n_state].reshape(n_steps + 1, 3)
            velocities = z[self._n_state : self._n_state + self._n_input].reshape(n_steps, 3)
            # Deepest predicted point inside the keep-out region (its half-planes), slack or
            # a start inside included; 0 for a plan that stays out.
            inside = offsets - s.solver_buffer - np.einsum("ij,ij->i", normals, poses[1:, :2])
            violation = float(max(inside.max(), 0.0))
            command = velocities[0].copy()
            self._previous_positions = poses[1:, :2].copy()
            self._previous_yaws = poses[:-1, 2].copy()
        else:
            poses = np.tile(pose, (n_steps + 1, 1))
            velocities = np.zeros((n_steps, 3))
            command = _brake(velocity, step * s.control_period)
            violation = 0.0
            self._previous_positions = None
            self._previous_yaws = None
        return MpcResult(
            velocity=command,
            status=solution.status,
            predicted_poses=poses,
            predicted_velocities=velocities,
            reference=reference,
            goal_reached=self.goal_reached(pose, velocity),
            iterations=solution.iterations,
            keep_out_violation=violation,
        )

    def goal_reached(self, pose: np.ndarray, velocity: np.ndarray) -> bool:
        """Within the goal tolerances and nearly at rest."""
        if self._plan is None:
            return False
        s, goal = self.settings, self._plan.goal
        return (
            float(np.linalg.norm(pose[:2] - goal[:2])) <= s.goal_position_tolerance
            and abs(wrap_angle(float(pose[2] - goal[2]))) <= s.goal_yaw_tolerance
            and float(np.linalg.norm(velocity[:2])) <= s.goal_speed_tolerance
        )


def _brake(velocity: np.ndarray, max_change: np.ndarray) -> np.ndarray:
    """Velocity one acceleration-limited step closer to zero."""
    return np.sign(velocity) * np.maximum(np.abs(velocity) - max_change, 0.0)
