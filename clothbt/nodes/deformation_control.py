"""DeformationControl: drive chosen features to their targets, model free (eqs. 6-7)."""

from __future__ import annotations

import numpy as np

from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, StatefulActionNode
from clothbt.control import (
    BroydenJacobian,
    DeformationController,
    StagnationDetector,
    TableBarrierDeformationController,
)
from clothbt.control.deformation import diminishing_rigidity
from clothbt.task import TaskNode, TcpMotion, nearest_visible_feature

STACKED_TOLERANCE_HELP = (
    "m; converging (no more progress) below this stacked error is SUCCESS (the paper's "
    "criterion); 0: off"
)


class DeformationControl(TaskNode, StatefulActionNode):
    """The paper's deformation controller on the grasped cloth: the end-effector velocity
    u = J^+ K (y* - y) through a Broyden-updated deformation Jacobian J (identity per
    feature at start, a diminishing-rigidity prior with `rigidity_length`, or the follow
    weights `prior` of a grasp chosen anywhere on the cloth), realised by the arm through the
    IK QP. With `cbf` a control-barrier filter keeps every controlled feature on the table
    top. With `reach_limit` the tcp stays within the arm's reach and over the table top: a
    grasp away from the features may drag them only as far as the arm reaches.

    y stacks the xy of `features`. J is updated from the measured displacements once the
    gripper has moved `min_step` since the last update (smaller steps are noise). A feature
    hidden from the camera (the arm passes over markers) is predicted by the task's feature
    memory: the held one moves with the gripper, another from its last sighting through J;
    a frame in which one cannot be known holds the gripper still.

    SUCCESS when every controlled feature is within `tolerance` of its target, with
    `stop_when_spread` when every feature of the scene is within its tolerance (less
    `spread_margin`: the cloth is spread, stop at once),
    when the error stops decreasing below `stacked_tolerance` (converged), or when the
    command has been held at the reach limit for `limit_hold` s. FAILURE after `timeout` s,
    on stagnation (the stacked error improved by less than `min_progress` over
    `stagnation_window` s: a local minimum), when the gripper no longer holds the cloth, or
    when a controlled feature stays unknown for `blind_timeout` s.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("features", list[int], description="ids of the features to regulate"),
            InputPort(
                "grasped_feature",
                int,
                -1,
                "the feature held by the gripper, tracked "
                "through the gripper's motion while it hides it (-1: the nearest)",
            ),
            InputPort("gain", float, 3.5, "K, 1/s", range="(0, inf)"),
            InputPort("alpha", float, 0.1, "Broyden update rate", range="(0, 1]"),
            InputPort(
                "rigidity_length",
                float,
                0.0,
                "m; > 0 starts J from the diminishing-rigidity prior exp(-distance/length) "
                "(0: from the identity, as the paper)",
                range="[0, inf)",
            ),
            InputPort(
                "prior",
                list[float],
                [],
                "follow weight of each controlled feature: J starts from w_i I per feature "
                "(empty: see rigidity_length)",
            ),
            InputPort(
                "tolerance", float, 0.0, "m per feature; 0: the scene's tolerance", range="[0, inf)"
            ),
            InputPort(
                "stop_when_spread",
                bool,
                False,
                "end the control as soon as every feature of the scene is within the "
                "scene's tolerance less `spread_margin`",
            ),
            InputPort(
                "spread_margin",
                float,
                0.003,
                "m inside the tolerance (camera noise)",
                range="[0, inf)",
            ),
            InputPort("reach_limit", bool, False, "keep the tcp in reach and over the table"),
            InputPort("reach_margin", float, 0.03, "m inside the reach the tcp keeps"),
            InputPort("limit_hold", float, 1.5, "s held at the reach limit before SUCCESS"),
            InputPort("stacked_tolerance", float, 0.0, STACKED_TOLERANCE_HELP, range="[0, inf)"),
            InputPort("timeout", float, 60.0, "s", range="(0, inf)"),
            InputPort("max_speed", float, 0.05, "m/s, end-effector speed bound", range="(0, inf)"),
            InputPort("cbf", bool, False, "keep the features on the table (barrier filter)"),
            InputPort("lift", float, 0.01, "m the grasped point is raised while dragging"),
            InputPort("min_step", float, 0.002, "m of gripper motion per Jacobian update"),
            InputPort(
                "hold_last_s",
                float,
                30.0,
                "s a hidden feature is predicted from its last sighting through the Jacobian",
            ),
            InputPort(
                "blind_timeout",
                float,
                5.0,
                "s a controlled feature may stay unknown (the gripper held still) before FAILURE",
            ),
            InputPort("stagnation_window", float, 6.0, "s"),
            InputPort("min_progress", float, 0.003, "m of error decrease per window"),
            OutputPort("final_error", float, description="m, stacked error at the end"),
        ]

    def on_start(self) -> NodeStatus:
        task = self.task
        self._ids = [int(f) for f in self.get_input("features")]
        unknown = [f for f in self._ids if f not in task.targets]
        if not self._ids or unknown:
            raise ValueError(f"features {unknown or self._ids} are not features of the scene")
        self._y_star = np.concatenate([task.targets[f] for f in self._ids])
        self._motion = TcpMotion(task)
        tcp = self._motion.tcp_position()
        now = self.clock.now()
        self._grasped = self._grasped_feature(tcp)
        self._jacobian = BroydenJacobian(
            2 * len(self._ids), 2, alpha=self.get_input("alpha"),
            min_step=self.get_input("min_step"), J0=self._initial_jacobian(tcp),
        )  # fmt: skip
        gain, speed = self.get_input("gain"), self.get_input("max_speed")
        self._controller: DeformationController | TableBarrierDeformationController
        if self.get_input("cbf"):
            self._controller = TableBarrierDeformationController(
                self._jacobian, task.table, gain, speed
            )
        else:
            self._controller = DeformationController(self._jacobian, gain, speed)
        self._tolerance = self.get_input("tolerance") or task.scene.tolerance
        self._spread_tolerance = (
            task.scene.tolerance - self.get_input("spread_margin")
            if self.get_input("stop_when_spread")
            else 0.0
        )
        self._reach_xy = self._reach_radius() if self.get_input("reach_limit") else None
        self._arm_base_xy = task.arm_base_position()[:2]
        self._limit_hold = self.get_input("limit_hold")
        self._blocked_since: float | None = None
        self._stacked_tolerance = self.get_input("stacked_tolerance")
        self._hold_z = max(tcp[2], task.table_height) + self.get_input("lift")
        # Features seen before now moved only from here on (the cloth was not held).
        task.memory.start_pull(now, tcp[:2])
        self._hold_last = self.get_input("hold_last_s")
        self._blind_timeout = self.get_input("blind_timeout")
        self._blind_since: float | None = None
        self._last_error = float("nan")
        self._deadline = now + self.get_input("timeout")
        self._stagnation = StagnationDetector(
            self.get_input("stagnation_window"), self.get_input("min_progress")
        )
        task.log.event(now, f"deformation control of features {self._ids}")
        return NodeStatus.RUNNING

    def _measure(self, tcp: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
        """(stacked xy of the controlled features, which of its rows the camera measured),
        or None when one cannot be known.

        A hidden feature comes from the task's memory: the grasped one, which the gripper
        hides from the camera, moves with the gripper (fixed-point contact); another one is
        predicted from its last sighting through J (its rows: how it follows the gripper)
        for `hold_last_s`; after that, or if it was never seen, the frame is unusable.
        """
        task = self.task
        frame = task.observe()
        now = self.clock.now()
        rows = []
        measured = []
        for row, fid in enumerate(self._ids):
            index = int(np.flatnonzero(frame.ids == fid)[0])
            seen = bool(frame.visible[index])
            measured += [seen, seen]
            if seen:
                xy = frame.xyz[index, :2].copy()
            else:
                predicted = task.memory.predicted_xy(
                    fid, tcp[:2], now, follows=self._jacobian.J[2 * row : 2 * row + 2],
                    max_age_s=self._hold_last,
                )  # fmt: skip
                if predicted is None:
                    return None
                xy = predicted
            rows.append(xy)
        return np.concatenate(rows), np.array(measured)

    def on_running(self) -> NodeStatus:
        task = self.task
        now = self.clock.now()
        if not task.gripper.is_grasping():
            return self._finish(NodeStatus.FAILURE, "contact with the cloth lost")
        if now > self._deadline:
            return self._finish(NodeStatus.FAILURE, "timed out")
        tcp = self._motion.tcp_position()
        measurement = self._measure(tcp)
        if measurement is None:  # a marker is hidden: hold still, learn nothing from this frame
            self._motion.move_with(np.array([0.0, 0.0, 2.0 * (self._hold_z - tcp[2])]))
            self._jacobian.interrupt()
            if self._blind_since is None:
                self._blind_since = now
            elif now - self._blind_since > self._blind_timeout:
                return self._finish(NodeStatus.FAILURE, "controlled features not visible")
            return NodeStatus.RUNNING
        y, measured = measurement
        self._blind_since = None
        errors = np.linalg.norm((y - self._y_star).reshape(-1, 2), axis=1)
        stacked = float(np.linalg.norm(errors))
        self._last_error = stacked
        if float(errors.max()) <= self._tolerance:
            return self._finish(NodeStatus.SUCCESS, f"features within {self._tolerance} m")
        if self._spread_tolerance > 0.0 and self._cloth_spread(frame_errors=errors):
            return self._finish(NodeStatus.SUCCESS, "every feature of the scene within "
                                f"{self._spread_tolerance} m: the cloth is spread")  # fmt: skip
        if self._stagnation.update(now, stacked):
            if stacked <= self._stacked_tolerance:
                return self._finish(NodeStatus.SUCCESS, "converged below the stacked tolerance")
            return self._finish(NodeStatus.FAILURE, "stagnated (local minimum)")
        self._jacobian.observe(tcp[:2], y, measured)  # predicted rows teach J nothing
        u = self._controller.command(y, self._y_star)
        if self._reach_xy is not None:
            u, blocked = self._within_reach(u, tcp)
            if not blocked:
                self._blocked_since = None
            elif self._blocked_since is None:
                self._blocked_since = now
            elif now - self._blocked_since >= self._limit_hold:
                return self._finish(NodeStatus.SUCCESS, "held at the limit of the arm's reach")
        self._motion.move_with(np.array([u[0], u[1], 2.0 * (self._hold_z - tcp[2])]))
        return NodeStatus.RUNNING

    def _reach_radius(self) -> float:
        """m, the horizontal radius around the arm base the tcp keeps within."""
        task = self.task
        drop = float(task.arm_base_position()[2]) - task.table_height
        reach = float(np.sqrt(max(task.reach**2 - drop**2, 0.0)))
        margin: float = self.get_input("reach_margin")
        return reach - margin

    def _within_reach(self, u: np.ndarray, tcp: np.ndarray) -> tuple[np.ndarray, bool]:
        """The command without its components out of the reach disc or off the table top
        (2 cm inside its edges), and whether it was mostly blocked (< 30 % left)."""
        u = np.array(u, float)
        before = float(np.linalg.norm(u))
        offset = tcp[:2] - self._arm_base_xy
        distance = float(np.linalg.norm(offset))
        reach_xy = self._reach_xy
        assert reach_xy is not None  # only called with reach_limit
        if distance >= reach_xy and distance > 1e-9:
            outward = offset / distance
            u -= max(float(u @ outward), 0.0) * outward
        table = self.task.table
        local = table.points_in_table(tcp[:2])
        edge = table.half_size_xy - 0.02
        along = u @ table.rotation_table_to_world  # in the table frame
        for axis in range(2):
            if abs(local[axis]) >= edge[axis] and along[axis] * np.sign(local[axis]) > 0.0:
                along[axis] = 0.0
        u = table.rotation_table_to_world @ along
        return u, before > 1e-6 and float(np.linalg.norm(u)) < 0.3 * before

    def _cloth_spread(self, frame_errors: np.ndarray) -> bool:
        """Every scene feature within the spread tolerance: the controlled ones as measured or
        predicted now, the others as last seen (not held, they moved little meanwhile)."""
        if float(frame_errors.max()) > self._spread_tolerance:
            return False
        task = self.task
        for fid in task.feature_ids():
            if fid in self._ids:
                continue
            seen = task.memory.last_seen(fid)
            if seen is None:
                return False
            if float(np.linalg.norm(seen.xy - task.targets[fid])) > self._spread_tolerance:
                return False
        return True

    def _initial_jacobian(self, tcp: np.ndarray) -> np.ndarray | None:
        """The follow weights' prior if given; else None (the identity) unless a rigidity
        length is set; then the prior from where the features are now (the held one at the
        gripper, a hidden one where it was last seen, or at its target if never)."""
        prior = self.get_input("prior")
        if prior:
            if len(prior) != len(self._ids):
                raise ValueError(f"prior has {len(prior)} weights for {len(self._ids)} features")
            return np.kron(np.asarray(prior, float)[:, None], np.eye(2))
        length = self.get_input("rigidity_length")
        if length <= 0.0:
            return None
        task = self.task
        frame = task.observe()
        rows = []
        for fid in self._ids:
            index = int(np.flatnonzero(frame.ids == fid)[0])
            if fid == self._grasped:
                rows.append(tcp[:2])
            elif frame.visible[index]:
                rows.append(frame.xyz[index, :2])
            else:
                seen = task.memory.last_seen(fid)
                rows.append(seen.xy if seen is not None else task.targets[fid])
        return diminishing_rigidity(np.array(rows), tcp[:2], length)

    def _grasped_feature(self, tcp: np.ndarray) -> int:
        """The controlled feature held by the gripper: the port, else the grasp's, else the
        visible one nearest the tcp (-1: none). The memory then tracks it as the held one."""
        task = self.task
        memory = task.memory
        chosen = self.get_input("grasped_feature")
        if chosen < 0 and memory.held is not None:
            return memory.held.feature_id
        if chosen < 0:
            chosen = nearest_visible_feature(task.observe(), tcp, among=self._ids)
            if chosen is None:
                return -1
        if memory.held is None or memory.held.feature_id != chosen:
            seen = memory.last_seen(chosen)
            if seen is not None:  # not pulled before now: it is where it was seen
                memory.hold(chosen, seen.xy, tcp[:2])
            else:
                memory.release()
        return int(chosen)

    def _finish(self, status: NodeStatus, why: str) -> NodeStatus:
        self._motion.stop()
        error = self._last_error
        self.set_output("final_error", error)
        self.task.log.event(self.clock.now(), f"deformation control {status.name}: {why} "
                            f"(error {error:.4f} m)")  # fmt: skip
        return status

    def on_halted(self) -> None:
        self.task.arm.stop()
