"""Spreading any cloth the robot can see: where to stand, where to grasp, how the cloth
will follow, folded corners, and the bookkeeping of what grasps achieved.

Pure geometry and numpy (no simulator, no behavior tree), used by the task nodes:
`stops_around_table` (standing stops and their reach), `FollowModel` (how the cloth
follows a grasped point), `plan_grasp` (the best grasp anywhere on the perceived cloth,
pull-to-reach included), `find_fold` (a folded-over corner and how to lay it back),
`GraspHistory` (no regrasp without progress; when to give up).
"""

from __future__ import annotations

from .attempts import Attempt, GraspHistory, distinct_positions
from .folds import (
    FoldPlan,
    find_fold,
    flap_grasp,
    lift_for,
    mirror,
    pull_fold_into_reach,
    rigid_fit,
)
from .follow import FollowModel
from .grasp_choice import (
    ClothState,
    GraspDecision,
    GraspPlan,
    PlannerSettings,
    plan_grasp,
    planner_settings_for_base,
    task_cost,
)
from .polygon import contains, distance_to_boundary, sample_inside, signed_area
from .stops import StandingStop, horizontal_reach, stops_around_table, walking_distance

__all__ = [
    "Attempt",
    "ClothState",
    "FoldPlan",
    "FollowModel",
    "GraspDecision",
    "GraspHistory",
    "GraspPlan",
    "PlannerSettings",
    "StandingStop",
    "contains",
    "distance_to_boundary",
    "distinct_positions",
    "find_fold",
    "flap_grasp",
    "horizontal_reach",
    "lift_for",
    "mirror",
    "plan_grasp",
    "planner_settings_for_base",
    "pull_fold_into_reach",
    "rigid_fit",
    "sample_inside",
    "signed_area",
    "stops_around_table",
    "task_cost",
    "walking_distance",
]
