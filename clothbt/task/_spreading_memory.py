"""What the spreading decisions remember across a run: `TaskContext.spreading`."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:  # the control layer loads on first use: importing clothbt.task stays light
    from ..control.spreading import FollowModel, GraspHistory, PlannerSettings, StandingStop
    from ._context import TaskContext


@dataclass(frozen=True)
class UnfoldPass:
    """A pass made at a fold: the hidden feature it was for, where it grasped (m, world),
    the flap's area before (m^2), and whether it pulled the cloth under the fold (which
    leaves the flap as it is)."""

    feature: int
    grasp_xy: np.ndarray
    flap_area: float
    pull: bool


@dataclass
class SpreadingMemory:
    """What the spreading decisions keep across a run (`TaskContext.spreading`): the
    standing stops (built on first use), the grasp history (`GraspHistory`), the follow
    model and the planner's settings; per hidden feature, the unfolding passes (lay-backs)
    and pulls made; the last pass (`UnfoldPass`: the next look tells whether it left the
    fold as it was); the grasp points (2,) m whose carry dragged the cloth instead of
    turning a flap over (not grasped for a flap again), and the conditions already told as
    events."""

    unfold_passes: dict[int, int] = field(default_factory=dict)
    unfold_pulls: dict[int, int] = field(default_factory=dict)
    last_pass: UnfoldPass | None = None
    dragging_grasps: list[np.ndarray] = field(default_factory=list)
    reported: set[str] = field(default_factory=set)
    _history: GraspHistory | None = None
    _model: FollowModel | None = None
    _settings: PlannerSettings | None = None
    _stops: list[StandingStop] | None = None

    @property
    def history(self) -> GraspHistory:
        if self._history is None:
            from ..control.spreading import GraspHistory

            self._history = GraspHistory()
        return self._history

    @property
    def model(self) -> FollowModel:
        if self._model is None:
            from ..control.spreading import FollowModel

            self._model = FollowModel()
        return self._model

    def settings(self, task: TaskContext) -> PlannerSettings:
        """The planner's settings, its walking times those of the task's robot base."""
        if self._settings is None:
            from ..control.spreading import planner_settings_for_base

            self._settings = planner_settings_for_base(task.robot.base)
        return self._settings

    def stops(self, task: TaskContext) -> list[StandingStop]:
        """The standing stops around the task's table (the robot's arm and reach)."""
        if self._stops is None:
            from ..control.spreading import stops_around_table

            kinematics = task.kinematics
            home = np.asarray(task.robot.arm.home, float)
            arm_base = kinematics.arm_base_position_in_world(
                kinematics.configuration((0.0, 0.0, 0.0), home)
            )
            self._stops = stops_around_table(task.keep_out, arm_base, task.reach)
        return self._stops

    def report_once(self, key: str) -> bool:
        """True the first time `key` is asked about: a condition is told once per run."""
        if key in self.reported:
            return False
        self.reported.add(key)
        return True
