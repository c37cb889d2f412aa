"""Spreading any cloth the robot sees: the task-level decisions of the grasp-anywhere nodes.

What the cloth looks like now (`cloth_state`: the features seen with the arm out of view,
the perceived region), where the robot can stand (`SpreadingMemory.stops`, built once), the
next grasp (`choose_grasp`: anywhere on the perceived cloth, ranked by the follow model;
pull-to-reach included) and a folded corner to lay back first (`choose_unfold`). Each
decision first judges the previous attempt (`clothbt.control.spreading.GraspHistory`), so
that a grasp that achieved nothing is not repeated and the run gives up when several in a
row achieved nothing; a pass at a fold that left its flap as it was is told
(`_tell_fruitless_pass`).
The pure geometry is `clothbt.control.spreading`'s.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ._context import TaskContext
from ._errors import NothingToFix
from ._spreading_memory import UnfoldPass

if TYPE_CHECKING:  # the control layer loads on first use: importing clothbt.task stays light
    from ..adapters import ClothObservation, FeatureFrame
    from ..control.spreading import ClothState, FoldPlan, GraspPlan, StandingStop

MAX_UNFOLD_PASSES = 5  # per hidden feature: a fold laid back in part is smaller each pass
MAX_UNFOLD_PULLS = 3  # per hidden feature: pulls of the cloth under its fold into reach
MIN_FLAP_GRASP = 0.04  # m from the fold line: nearer, a pass lays back too little
DRAGGING_RADIUS = 0.06  # m around a grasp whose carry dragged the cloth: not grasped again
LAY_BACK_CLOTH_MOTION = 0.04  # m the seen features may move (median) as a flap is laid back
RESIDUAL_FOLD = 0.0005  # of the cloth's area: the least the end of a flap left folded lacks
FRUITLESS_PASS = 0.85  # of the flap's area: a lay-back pass that left more did nothing


@dataclass(frozen=True)
class GraspAction:
    """A grasp to make: the plan, and how to check the grasp (`check_feature` must follow
    the gripper by `follow_ratio` of its motion; -1: trust the gripper's contact sensing)."""

    plan: GraspPlan
    check_feature: int
    follow_ratio: float


@dataclass(frozen=True)
class UnfoldAction:
    """A pass at a folded corner: grasp at `grasp_xy` (m) from `stop` and carry the point to
    `place_xy`, `lift` m high on the way. `pull`: a drag of the cloth under the fold towards
    the stop (the flap lies beyond reach), else the flap itself is laid back."""

    fold: FoldPlan
    stop: StandingStop
    grasp_xy: np.ndarray
    place_xy: np.ndarray
    lift: float
    pull: bool

    @property
    def max_cloth_motion(self) -> float:
        """m the seen features may move during the carry, median (0: no limit): a pull
        drags the cloth by design; a flap laid back leaves the rest of it in place."""
        return 0.0 if self.pull else LAY_BACK_CLOTH_MOTION


def feature_rest_xy(task: TaskContext, feature_ids: tuple[int, ...]) -> np.ndarray:
    """(k, 2) m, each feature on the spread cloth in the cloth frame (centre origin)."""
    size = np.asarray(task.scene.cloth.size, float)
    uv = {f.id: np.asarray(f.uv, float) for f in task.scene.features}
    return np.array([(uv[f] - 0.5) * size for f in feature_ids])


def cloth_state(task: TaskContext, frame: FeatureFrame, cloth: ClothObservation) -> ClothState:
    """The cloth as seen in `frame` (taken with the arm out of view: a feature not seen is
    unknown, folded under or off the table) and the perceived region `cloth`."""
    from ..control.spreading import ClothState

    ids = tuple(task.feature_ids())
    xy = np.full((len(ids), 2), np.nan)
    for row, fid in enumerate(ids):
        index = int(np.flatnonzero(frame.ids == fid)[0])
        if frame.visible[index]:
            xy[row] = frame.xyz[index, :2]
    targets = np.array([task.targets[f] for f in ids])
    return ClothState(ids, xy, targets, cloth.outline_xy, float(task.scene.tolerance))


def judge_last_attempt(task: TaskContext, state: ClothState) -> None:
    """Record what the previous grasp achieved (the cost now; features now hidden)."""
    from ..control.spreading import task_cost

    memory = task.spreading
    aim = memory.settings(task).aim * state.tolerance
    memory.history.judge(task_cost(state.errors()[state.known], aim), int((~state.known).sum()))


def choose_grasp(task: TaskContext, frame: FeatureFrame, cloth: ClothObservation) -> GraspAction:
    """The next grasp anywhere on the cloth, from the stop that serves it best (see
    `clothbt.control.spreading.plan_grasp`), recorded as the pending attempt. Raises
    NothingToFix saying why when there is none, or when the last grasps made no progress."""
    from ..control.spreading import Attempt, plan_grasp, task_cost, walking_distance

    memory = task.spreading
    state = cloth_state(task, frame, cloth)
    judge_last_attempt(task, state)
    history = memory.history
    aim = memory.settings(task).aim * state.tolerance
    cost = task_cost(state.errors()[state.known], aim)
    if history.stuck():
        raise NothingToFix(
            f"the last {history.patience} grasps made no progress (task cost "
            f"{history.attempts[-history.patience].cost_before:.4f} -> {cost:.4f} m^2)"
        )
    x, y, _ = task.base.pose()
    if cost <= 0.0:
        seek = _seek_unseen(task, state, cost, np.array([x, y]))
        if seek is not None:
            return seek
    decision = plan_grasp(
        state, memory.stops(task), task.table, current_xy=np.array([x, y]),
        walking_distance=lambda a, b: walking_distance(task.keep_out, a, b),
        model=memory.model, settings=memory.settings(task),
        blocked=lambda xy: history.blocked(xy, cost),
        blocked_from=lambda stop, points: history.blocked_from(stop.xy, points, cost),
    )  # fmt: skip
    plan = decision.plan
    if plan is None:
        raise NothingToFix(decision.reason)
    history.start(Attempt(plan.grasp_xy.copy(), plan.stop.xy, cost,
                          hidden_before=int((~state.known).sum())))  # fmt: skip
    return GraspAction(plan, *_grasp_check(state, plan))


def _seek_unseen(
    task: TaskContext, state: ClothState, cost: float, base_xy: np.ndarray
) -> GraspAction | None:
    """Every feature seen is home, but some are not seen (no fold explains it: a crease or a
    ruck hides the marker): grasp the nearest such feature where it was last seen, from the
    stop nearest the base that reaches it, and regulate it (tracked through the gripper) to
    its target; the grasp and the release smooth the cloth over it. None when no unseen
    feature was ever seen, none is in reach, or each was tried without progress."""
    from ..control.spreading import Attempt, GraspPlan, walking_distance

    memory = task.spreading
    history = memory.history
    margin = memory.settings(task).reach_margin
    hidden = int((~state.known).sum())
    options = []
    for fid, known, target in zip(state.feature_ids, state.known, state.target_xy, strict=True):
        seen = task.memory.last_seen(fid)
        if known or seen is None or history.blocked(seen.xy, cost):
            continue
        xy = np.asarray(seen.xy, float)
        for stop in memory.stops(task):
            if stop.reaches(xy[None], margin)[0]:
                walk = walking_distance(task.keep_out, base_xy, stop.xy)
                options.append((walk, fid, xy, np.asarray(target, float), stop))
    if not options:
        return None
    _, fid, xy, target, stop = min(options, key=lambda option: option[0])
    plan = GraspPlan(
        stop=stop, grasp_xy=xy.copy(), drag_xy=target - xy, controlled=(int(fid),),
        weights=(1.0,), cost=cost, predicted_cost=cost, seconds=0.0, at_feature=int(fid),
        lagging=(int(fid),),
    )  # fmt: skip
    history.start(Attempt(xy.copy(), stop.xy, cost, hidden_before=hidden))
    task.log.event(task.clock.now(), f"feature {fid} is not seen, though nothing looks folded: "
                   "grasp it where it was last seen")  # fmt: skip
    return GraspAction(plan, int(fid), 0.5)


def _grasp_check(state: ClothState, plan: GraspPlan) -> tuple[int, float]:
    """The feature that shows the grasp holds (the one grasped, or one within 8 cm, which
    follows closely) and its follow ratio; (-1, 0) for a grasp away from every feature."""
    if plan.at_feature is not None:
        return plan.at_feature, 0.5
    distance = np.linalg.norm(state.feature_xy - plan.grasp_xy, axis=1)
    distance[~state.known] = np.inf
    nearest = int(np.argmin(distance))
    if distance[nearest] < 0.08:
        return int(state.feature_ids[nearest]), 0.4
    return -1, 0.0


def choose_unfold(
    task: TaskContext, frame: FeatureFrame, cloth: ClothObservation
) -> UnfoldAction | None:
    """A pass at a folded-over corner (see `clothbt.control.spreading.find_fold`), or None
    when nothing looks folded, or no fold can be handled (each told once as an event):
    passes used up, or neither the flap nor a pull bringing it nearer is in reach. A fold
    that cannot be handled gives way to the next one (two corners folded at one end, the
    larger beyond reach: hard-s6 with the Husky gave up at once)."""
    from ..control.spreading import Attempt, find_fold, task_cost

    memory = task.spreading
    state = cloth_state(task, frame, cloth)
    judge_last_attempt(task, state)
    visible = state.known
    ids = state.feature_ids
    for fid, seen in zip(ids, visible, strict=True):
        if seen:  # laid back (or never folded): a fold over it later starts afresh
            memory.unfold_passes.pop(fid, None)
            memory.unfold_pulls.pop(fid, None)
            if memory.last_pass is not None and memory.last_pass.feature == fid:
                memory.last_pass = None
    rest = feature_rest_xy(task, ids)
    features = np.where(visible[:, None], state.feature_xy, 0.0)
    width, depth = task.scene.cloth.size
    size = (float(width), float(depth))
    hidden = [int(fid) for fid, seen in zip(ids, visible, strict=True) if not seen]
    skipped: set[int] = set()
    while len(skipped) < len(hidden):
        candidates = [fid for fid in hidden if fid not in skipped]
        fold = find_fold(ids, visible, features, rest, size, cloth.outline_xy, cloth.area_m2,
                         only=candidates)  # fmt: skip
        worked_on = [fid for fid in candidates
                     if memory.unfold_passes.get(fid) or memory.unfold_pulls.get(fid)]  # fmt: skip
        if fold is None and worked_on:
            # a pass that grasped short of the tip leaves the end of the flap folded, its
            # feature still under it, and a pull may leave the flap looking smaller (hard-s4
            # with the Husky): look again at that corner alone, for the little it lacks
            fold = find_fold(ids, visible, features, rest, size, cloth.outline_xy,
                             cloth.area_m2, min_missing_fraction=RESIDUAL_FOLD,
                             only=worked_on)  # fmt: skip
        if fold is None:
            return None
        action = _pass_at(task, fold, cloth)
        if action is not None:
            counts = memory.unfold_pulls if action.pull else memory.unfold_passes
            counts[fold.feature] = counts.get(fold.feature, 0) + 1
            memory.last_pass = UnfoldPass(fold.feature, action.grasp_xy.copy(), fold.flap_area,
                                          action.pull)  # fmt: skip
            aim = memory.settings(task).aim * state.tolerance
            memory.history.start(Attempt(
                action.grasp_xy.copy(), action.stop.xy, task_cost(state.errors()[visible], aim),
                kind="unfold", feature=fold.feature, hidden_before=int((~visible).sum()),
            ))  # fmt: skip
            return action
        skipped.add(fold.feature)
    return None


def _pass_at(task: TaskContext, fold: FoldPlan, cloth: ClothObservation) -> UnfoldAction | None:
    """The next pass at this fold, or None when it cannot be handled (told once)."""
    memory = task.spreading
    now = task.clock.now()
    passes = memory.unfold_passes.get(fold.feature, 0)
    if passes >= MAX_UNFOLD_PASSES:
        if memory.report_once(f"passes {fold.feature}"):
            task.log.event(now, f"unfold: feature {fold.feature} still folded under after "
                           f"{passes} passes; spreading the rest")  # fmt: skip
        return None
    if not task.table.contains_xy(fold.corner_xy[None])[0]:
        # the cloth hangs over the table's edge there (the camera sees the region on the
        # table top only): laying that "flap back" would drag the cloth off the table
        if memory.report_once(f"edge {fold.feature}"):
            task.log.event(now, f"unfold: feature {fold.feature} is not seen, but its "
                           "corner would lie beyond the table's edge: not a fold; spreading "
                           "the rest")  # fmt: skip
        return None
    stops = memory.stops(task)
    _tell_fruitless_pass(task, fold)
    action = _lay_back(task, fold, stops)
    pulls = memory.unfold_pulls.get(fold.feature, 0)
    if action is None and pulls < MAX_UNFOLD_PULLS:
        action = _pull_nearer(task, fold, stops, cloth)
    if action is None and pulls >= MAX_UNFOLD_PULLS:
        if memory.report_once(f"pulls {fold.feature}"):
            task.log.event(now, f"unfold: the fold over feature {fold.feature} is still beyond "
                           f"reach after {pulls} pulls; spreading the rest")  # fmt: skip
        return None
    if action is None and memory.dragging_grasps and _lay_back(task, fold, stops, False):
        if memory.report_once(f"dragging {fold.feature}"):
            task.log.event(now, f"unfold: the flap over feature {fold.feature} is only reached "
                           "where a carry dragged the cloth; spreading the rest")  # fmt: skip
        return None
    if action is None and memory.report_once(f"reach {fold.feature}"):
        task.log.event(now, f"unfold: the fold over feature {fold.feature} lies beyond the "
                       "arm's reach from every standing pose; spreading the rest")  # fmt: skip
    return action


def _tell_fruitless_pass(task: TaskContext, fold: FoldPlan) -> None:
    """Tell when the last pass at this fold left it as it was (or made it larger). Only
    told: the next pass is chosen as the first was. Sending the passes after two such
    further into the flap, or pulling the cloth so that a deeper point came into reach,
    was tried: it turned no failed hard scene into a success and failed hard-s2 with the
    A1 (README, "A pass that left its fold as it was")."""
    memory = task.spreading
    last = memory.last_pass
    if last is None or last.feature != fold.feature:
        return
    memory.last_pass = None
    if memory.history.attempts[-1].kind != "unfold":
        return  # other grasps came after it: the flap is not that pass's doing alone
    if (not last.pull and not _dragged(task, last.grasp_xy)
            and fold.flap_area > FRUITLESS_PASS * last.flap_area):  # fmt: skip
        height = float(fold.line_distance(last.grasp_xy[None])[0])
        task.log.event(task.clock.now(), f"unfold: the pass at feature {fold.feature} "
                       f"{height:.3f} m from the fold line left it as it was (flap "
                       f"{last.flap_area:.3f} -> {fold.flap_area:.3f} m^2)")  # fmt: skip


def _dragged(task: TaskContext, grasp_xy: np.ndarray) -> bool:
    """Whether the carry from this grasp dragged the cloth (it is told apart, and avoided)."""
    dragging = np.array(task.spreading.dragging_grasps).reshape(-1, 2)
    return bool(np.any(np.linalg.norm(dragging - grasp_xy, axis=1) < 0.5 * DRAGGING_RADIUS))


def _on_table_top(task: TaskContext, inset: float) -> Callable[[np.ndarray], np.ndarray]:
    """bool per world xy point: `inset` m or more inside the table top's edge."""
    return functools.partial(task.table.contains_xy, grow=-inset)


def _lay_back(task: TaskContext, fold: FoldPlan, stops: list[StandingStop],
              avoid_dragging: bool = True) -> UnfoldAction | None:  # fmt: skip
    from ..control.spreading import flap_grasp, lift_for

    # where the corner belongs, which may be at the table's edge; not where a carry dragged
    # the cloth (the grasp held the layer under the flap)
    dragging = np.array(task.spreading.dragging_grasps).reshape(-1, 2)

    def away_from_dragging(points: np.ndarray) -> np.ndarray:
        if not avoid_dragging or not len(dragging):
            return np.ones(len(points), dtype=bool)
        gaps = np.linalg.norm(points[:, None, :] - dragging[None, :, :], axis=2)
        return np.asarray(np.all(gaps >= DRAGGING_RADIUS, axis=1))

    chosen = flap_grasp(fold, stops, place_allowed=_on_table_top(task, 0.0),
                        grasp_allowed=away_from_dragging)  # fmt: skip
    if chosen is None:
        return None
    stop, grasp, place = chosen
    height = float(fold.line_distance(grasp[None])[0])
    tip = float(fold.line_distance(fold.tip_xy[None])[0])
    if height < min(MIN_FLAP_GRASP, 0.5 * tip):
        return None
    lift = lift_for(float(np.linalg.norm(place - grasp)))
    return UnfoldAction(fold, stop, grasp, place, lift, pull=False)


def _pull_nearer(
    task: TaskContext, fold: FoldPlan, stops: list[StandingStop], cloth: ClothObservation
) -> UnfoldAction | None:
    from ..control.spreading import pull_fold_into_reach

    chosen = pull_fold_into_reach(fold, stops, cloth.outline_xy, _on_table_top(task, 0.02),
                                  model=task.spreading.model)  # fmt: skip
    if chosen is None:
        return None
    stop, grasp, drag = chosen
    return UnfoldAction(fold, stop, grasp, grasp + drag, lift=0.01, pull=True)
