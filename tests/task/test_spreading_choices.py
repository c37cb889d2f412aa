"""The grasp-anywhere decisions on the complete fake context of the shipped robot: the
next grasp (anywhere on the perceived cloth), the bookkeeping that never repeats a grasp
that achieved nothing and gives up with the reason, and a folded corner to lay back."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from clothbt.adapters import ClothObservation
from clothbt.control.spreading import Attempt
from clothbt.control.spreading.polygon import contains, sample_inside
from clothbt.task import NothingToFix, choose_grasp, choose_unfold
from clothbt.testing import fake_task_context

HEIGHT = 0.28
SIZE = (1.0, 0.4)
UV = {1: (0.95, 0.9), 2: (0.05, 0.9), 3: (0.05, 0.1), 4: (0.95, 0.1)}


class Cloth:
    """A cloth sensor reporting a fixed outline (m, world) and area (m^2)."""

    def __init__(self, outline, area=None):
        self.outline = np.asarray(outline, float)
        x, y = self.outline[:, 0], self.outline[:, 1]
        shoelace = 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))
        self.area = shoelace if area is None else area

    def cloth(self) -> ClothObservation:
        return ClothObservation(0.0, self.outline, self.area)


@pytest.fixture
def scene_file(tmp_path):
    """A 1.0 x 0.4 m cloth spread at (0, -0.1) on a 1.6 x 0.8 m table; the robot starts in
    front of the -y side."""
    return write_scene(tmp_path)


def write_scene(tmp_path, table=(1.6, 0.8), cloth_y=-0.1):
    scene = {
        "table": {"size": list(table), "height": HEIGHT},
        "cloth": {"size": list(SIZE), "resolution": [11, 5], "mass": 0.3,
                  "pose": {"position": [0.0, cloth_y]}},
        "features": [{"id": i, "uv": list(uv), "marker": i} for i, uv in UV.items()],
        "tolerance": 0.03,
        "camera": {"position": [0, 0, 2], "look_at": [0, 0, HEIGHT], "fov_deg": 60,
                   "resolution": [640, 480], "rate_hz": 30},
        "robot_start": {"position": [0.0, -table[1] / 2 - 0.4], "yaw": 1.5708},
        "safe_distance": 0.1, "max_time": 60,
    }  # fmt: skip
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump(scene))
    return path


def rectangle(cx, cy, sx, sy):
    return [[cx - sx / 2, cy - sy / 2], [cx + sx / 2, cy - sy / 2],
            [cx + sx / 2, cy + sy / 2], [cx - sx / 2, cy + sy / 2]]  # fmt: skip


def displaced(ctx, shift):
    """Every feature moved by `shift` (m) from its target; the outline with them."""
    for fid, target in ctx.targets.items():
        ctx.features.move(fid, (target[0] + shift[0], target[1] + shift[1], HEIGHT))
    ctx.cloth = Cloth(rectangle(shift[0], -0.1 + shift[1], *SIZE))


def test_a_grasp_on_the_cloth_within_reach_that_brings_it_back(scene_file):
    ctx = fake_task_context(scene=scene_file)
    displaced(ctx, (0.0, 0.12))  # slid 12 cm away from the robot
    action = choose_grasp(ctx, ctx.observe(), ctx.cloth.cloth())
    plan = action.plan
    assert plan.stop.reaches(plan.grasp_xy[None], 0.04)[0]
    assert ctx.cloth.cloth().contains(plan.grasp_xy[None])[0]
    assert plan.drag_xy[1] < -0.05  # back towards -y
    assert plan.predicted_cost < 0.5 * plan.cost
    assert ctx.spreading.history.pending is not None


def test_a_grasp_that_achieved_nothing_is_not_repeated_and_the_run_gives_up(scene_file):
    ctx = fake_task_context(scene=scene_file)
    displaced(ctx, (0.0, 0.12))
    chosen = []
    with pytest.raises(NothingToFix, match="made no progress") as stop:
        for _ in range(10):  # the cloth never moves: every grasp achieves nothing
            chosen.append(choose_grasp(ctx, ctx.observe(), ctx.cloth.cloth()).plan.grasp_xy)
    assert len(chosen) == ctx.spreading.history.patience
    for a in range(len(chosen)):
        for b in range(a):
            assert np.linalg.norm(chosen[a] - chosen[b]) >= ctx.spreading.history.radius
    assert "task cost" in str(stop.value)


def test_nothing_to_do_is_said_with_the_reason(scene_file):
    ctx = fake_task_context(scene=scene_file)
    ctx.cloth = Cloth(rectangle(0.0, -0.1, *SIZE))
    with pytest.raises(NothingToFix, match="every feature is home"):
        choose_grasp(ctx, ctx.observe(), ctx.cloth.cloth())


def folded_corner(ctx, leg, cy=-0.1):
    """The cloth (centred at (0, cy) m) with its (+x, -y) corner folded over along a line
    `leg` m from it along both edges, feature 4's marker under it; returns the corner."""
    hx, hy = SIZE[0] / 2, SIZE[1] / 2
    outline = [[-hx, cy - hy], [hx - leg, cy - hy], [hx, cy - hy + leg], [hx, cy + hy],
               [-hx, cy + hy]]  # fmt: skip
    ctx.cloth = Cloth(outline)
    ctx.features.hide(4)
    return np.array([hx, cy - hy])


def test_a_folded_corner_is_laid_back_from_a_stop_that_reaches_it(scene_file):
    ctx = fake_task_context(scene=scene_file)
    corner = folded_corner(ctx, 0.2)
    action = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action is not None and action.fold.feature == 4 and not action.pull
    assert action.stop.reaches(np.array([action.grasp_xy, action.place_xy]), 0.02).all()
    assert np.linalg.norm(action.place_xy - corner) < np.linalg.norm(action.grasp_xy - corner)
    assert action.lift >= 0.05
    assert ctx.spreading.unfold_passes == {4: 1}
    # passes that each lay back part of the flap stop after the maximum (five)
    for leg in (0.18, 0.16, 0.145, 0.13, 0.12, 0.11):
        folded_corner(ctx, leg)
        if choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None:
            break
    assert ctx.spreading.unfold_passes == {4: 5}
    assert [m for _, m in ctx.log.events] == [
        "unfold: feature 4 still folded under after 5 passes; spreading the rest"
    ]
    # nothing folded: no action
    ctx.features.show(4)
    assert choose_unfold(ctx, ctx.observe(), Cloth(rectangle(0.0, -0.1, *SIZE)).cloth()) is None


def test_no_pass_grasps_where_a_carry_dragged_the_cloth(scene_file):
    ctx = fake_task_context(scene=scene_file)
    folded_corner(ctx, 0.2)
    first = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert first is not None and first.max_cloth_motion > 0.0  # a lay-back leaves the cloth
    # its carry dragged the cloth (CarryGraspedPoint remembers where): grasped elsewhere
    ctx.spreading.dragging_grasps.append(first.grasp_xy)
    second = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert second is not None and np.linalg.norm(second.grasp_xy - first.grasp_xy) >= 0.06
    # every point of the flap dragged it: no pass, said once
    ctx.spreading.dragging_grasps.extend(sample_inside(first.fold.flap_xy, 0.03))
    ctx.spreading.dragging_grasps.extend(first.fold.flap_xy)
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None
    said = [m for _, m in ctx.log.events if "where a carry dragged the cloth" in m]
    assert said == ["unfold: the flap over feature 4 is only reached where a carry dragged "
                    "the cloth; spreading the rest"]  # fmt: skip


def test_a_fold_that_cannot_be_handled_gives_way_to_the_next_one(scene_file):
    # corners 4 (+x, -y) and 2 (-x, +y) folded over; feature 4's passes are used up: the
    # fold over feature 2 gets the pass (hard-s6 with the Husky gave up at once)
    ctx = fake_task_context(scene=scene_file)
    hx, hy, cy, leg4, leg2 = SIZE[0] / 2, SIZE[1] / 2, -0.1, 0.2, 0.15
    ctx.cloth = Cloth([[-hx, cy - hy], [hx - leg4, cy - hy], [hx, cy - hy + leg4],
                       [hx, cy + hy], [-hx + leg2, cy + hy], [-hx, cy + hy - leg2]])  # fmt: skip
    ctx.features.hide(4, 2)
    first = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert first is not None and first.fold.feature == 4  # the larger flap first
    ctx.spreading.unfold_passes[4] = 5
    action = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action is not None and action.fold.feature == 2
    assert np.linalg.norm(action.fold.corner_xy - [-hx, cy + hy]) < 0.02
    counted = ctx.spreading.unfold_pulls if action.pull else ctx.spreading.unfold_passes
    assert counted[2] == 1 and ctx.spreading.unfold_passes[4] == 5
    assert [m for _, m in ctx.log.events if "still folded under" in m] == [
        "unfold: feature 4 still folded under after 5 passes; spreading the rest"
    ]


def test_the_end_of_a_flap_left_folded_gets_a_pass_of_its_own_after_a_lay_back(scene_file):
    ctx = fake_task_context(scene=scene_file)
    corner = folded_corner(ctx, 0.05)  # one 5 cm mesh cell: less than a fold must lack
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None  # no pass yet
    ctx.spreading.unfold_passes[4] = 1  # a lay-back pass at feature 4 grasped short of the tip
    action = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action is not None and action.fold.feature == 4 and not action.pull
    np.testing.assert_allclose(action.grasp_xy, action.fold.tip_xy)  # the tip itself
    np.testing.assert_allclose(action.place_xy, corner, atol=0.01)  # to the corner
    assert ctx.spreading.unfold_passes == {4: 2}
    # that pass at the tip left the end as it was: it is told, and the tip is grasped again
    # (its grasp may have slipped), up to the passes' limit
    retry = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert retry is not None and not retry.pull
    np.testing.assert_allclose(retry.grasp_xy, action.grasp_xy)
    tip_height = float(action.fold.line_distance(action.grasp_xy[None])[0])
    assert [m for _, m in ctx.log.events if "the pass at" in m] == [
        f"unfold: the pass at feature 4 {tip_height:.3f} m from the fold line left it as it "
        f"was (flap {action.fold.flap_area:.3f} -> {retry.fold.flap_area:.3f} m^2)"
    ]


def test_a_fold_that_looks_small_after_a_pull_is_still_found(scene_file):
    # a pull at feature 4's fold was made (hard-s4 with the Husky: after it the flap lacked
    # less than a fold must, and was left with its marker under when pulls were counted
    # apart from the lay-back passes)
    ctx = fake_task_context(scene=scene_file)
    folded_corner(ctx, 0.05)
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None
    ctx.spreading.unfold_pulls[4] = 1
    action = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action is not None and action.fold.feature == 4


def test_a_pass_that_left_the_fold_as_it_was_is_told_and_made_again(tmp_path):
    # the cloth 5 cm beyond the table's middle: the stops reach 4 cm into the 18 cm flap;
    # a pass there that laid back nothing is told, and made again (its grasp may have
    # slipped: hard-s3 with the A1 laid its flap back at the second pass at one point)
    ctx = fake_task_context(scene=write_scene(tmp_path, cloth_y=0.05))
    folded_corner(ctx, 0.25, cy=0.05)
    first = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert first is not None and not first.pull
    first_height = float(first.fold.line_distance(first.grasp_xy[None])[0])
    assert first_height < 0.05
    for _ in range(2):  # the fold as it was, twice
        again = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
        assert again is not None and not again.pull
        np.testing.assert_allclose(again.grasp_xy, first.grasp_xy)
    told = [m for _, m in ctx.log.events if "left it as it was" in m]
    assert told == [f"unfold: the pass at feature 4 {first_height:.3f} m from the fold line "
                    "left it as it was (flap 0.031 -> 0.031 m^2)"] * 2  # fmt: skip
    assert ctx.spreading.unfold_passes == {4: 3}
    # a grasp between the pass and the next look: the flap is not the pass's doing alone
    ctx3 = fake_task_context(scene=write_scene(tmp_path, cloth_y=0.05))
    folded_corner(ctx3, 0.25, cy=0.05)
    assert choose_unfold(ctx3, ctx3.observe(), ctx3.cloth.cloth()) is not None
    ctx3.spreading.history.judge(0.0, hidden_now=1)  # the pass, then a spreading grasp
    ctx3.spreading.history.start(Attempt(np.zeros(2), np.zeros(2), cost_before=0.0))
    assert choose_unfold(ctx3, ctx3.observe(), ctx3.cloth.cloth()) is not None
    assert not any("left it as it was" in m for _, m in ctx3.log.events)
    # a pass that shrank the flap is no such pass
    ctx2 = fake_task_context(scene=write_scene(tmp_path, cloth_y=0.05))
    folded_corner(ctx2, 0.25, cy=0.05)
    assert choose_unfold(ctx2, ctx2.observe(), ctx2.cloth.cloth()) is not None
    folded_corner(ctx2, 0.21, cy=0.05)  # 70 % of the flap left
    assert choose_unfold(ctx2, ctx2.observe(), ctx2.cloth.cloth()) is not None
    assert not any("left it as it was" in m for _, m in ctx2.log.events)


def test_a_fold_beyond_reach_is_first_pulled_nearer_by_the_cloth_under_it(tmp_path):
    # a 1.0 m deep table with the cloth 0.1 m beyond its middle: no stop reaches 4 cm into
    # the flap (hard-s2 of the sweep with the Husky's shorter arm)
    ctx = fake_task_context(scene=write_scene(tmp_path, table=(1.6, 1.0), cloth_y=0.1))
    folded_corner(ctx, 0.2, cy=0.1)
    action = choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action is not None and action.fold.feature == 4 and action.pull
    assert action.max_cloth_motion == 0.0  # a pull drags the cloth by design
    assert action.stop.reaches(np.array([action.grasp_xy, action.place_xy]), 0.02).all()
    assert ctx.cloth.cloth().contains(action.grasp_xy[None])[0]
    assert not contains(action.fold.flap_xy, action.grasp_xy[None])[0]  # the cloth under it
    drag, to_base = action.place_xy - action.grasp_xy, action.stop.arm_base_xy - action.grasp_xy
    assert drag @ to_base > 0.99 * np.linalg.norm(drag) * np.linalg.norm(to_base)
    assert 0.02 < np.linalg.norm(drag) <= 0.35
    assert ctx.spreading.unfold_pulls == {4: 1} and ctx.spreading.unfold_passes == {}
    # pulls are not lay-backs, but they too are bounded: three per fold
    for _ in range(5):
        choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth())
    assert ctx.spreading.unfold_pulls == {4: 3} and ctx.spreading.unfold_passes == {}
    assert [m for _, m in ctx.log.events if "beyond reach" in m] == [
        "unfold: the fold over feature 4 is still beyond reach after 3 pulls; spreading the rest"
    ]


def clipped_at(polygon, x_max):
    """The convex polygon's part with x <= x_max (m)."""
    out = []
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0), strict=True):
        if a[0] <= x_max:
            out.append(a)
        if (a[0] - x_max) * (b[0] - x_max) < 0.0:
            out.append(a + (b - a) * (x_max - a[0]) / (b[0] - a[0]))
    return np.array(out)


def test_a_cloth_hanging_over_the_edge_is_no_fold_to_lay_back(scene_file):
    # slid 0.4 m towards +x and turned 25 degrees: its corner at feature 4 hangs over the
    # table's edge (x = 0.8 m), the marker is not seen, and the region the camera sees on
    # the table top is cut there like a fold (normal-s15 of the sweep: "laying it back"
    # dragged the cloth off the table)
    ctx = fake_task_context(scene=scene_file)
    yaw, centre, shift = np.radians(25.0), np.array([0.0, -0.1]), np.array([0.4, 0.0])
    turn = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    for fid, target in ctx.targets.items():
        x, y = turn @ (np.asarray(target[:2]) - centre) + centre + shift
        ctx.features.move(fid, (x, y, HEIGHT))
    spread = (np.array(rectangle(0.0, -0.1, *SIZE)) - centre) @ turn.T + centre + shift
    ctx.cloth = Cloth(clipped_at(spread, 0.8))
    ctx.features.hide(4)
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None
    assert choose_unfold(ctx, ctx.observe(), ctx.cloth.cloth()) is None
    said = [m for _, m in ctx.log.events if "beyond the table's edge" in m]
    assert said == ["unfold: feature 4 is not seen, but its corner would lie beyond the "
                    "table's edge: not a fold; spreading the rest"]  # fmt: skip
    assert ctx.spreading.unfold_passes == {}


def test_a_marker_no_longer_seen_on_a_flat_cloth_is_grasped_where_it_was_last_seen(scene_file):
    # every feature seen is home and the outline shows no fold, but marker 3 went unseen (a
    # crease): the cloth cannot be confirmed spread, so the robot grasps it there; after
    # `patience` grasps that changed nothing it gives up with the reason
    ctx = fake_task_context(scene=scene_file)
    ctx.cloth = Cloth(rectangle(0.0, -0.1, *SIZE))
    last_seen = ctx.targets[3] + np.array([0.01, 0.0])
    ctx.features.move(3, (*last_seen, HEIGHT))
    ctx.observe()
    ctx.features.hide(3)
    action = choose_grasp(ctx, ctx.observe(), ctx.cloth.cloth())
    assert action.plan.at_feature == 3 and action.plan.controlled == (3,)
    assert action.plan.grasp_xy == pytest.approx(last_seen)
    assert action.plan.stop.reaches(last_seen[None], 0.04)[0]
    assert action.check_feature == 3
    with pytest.raises(NothingToFix, match="made no progress"):
        for _ in range(10):
            choose_grasp(ctx, ctx.observe(), ctx.cloth.cloth())
