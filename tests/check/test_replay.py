"""The check on synthetic Panda solutions: valid ones pass, each corruption is caught."""

from __future__ import annotations

from typing import Any

import pytest
import solution_builders as build

from taskc.check import CheckReport, check_document
from taskc.errors import ConfigError
from taskc.record.solution_file import SolutionDocument, parse_solution


def corrupted(document: SolutionDocument) -> tuple[dict[str, Any], Any]:
    data = document.model_dump(mode="json", exclude_none=True)
    return data, data["solutions"][0]["segments"]


def check(data: dict[str, Any] | SolutionDocument) -> CheckReport:
    document = data if isinstance(data, SolutionDocument) else parse_solution(data)
    return check_document(document)


def texts(report: CheckReport) -> list[str]:
    return [str(f) for f in report.findings]


def test_a_smooth_move_above_a_table_passes(panda):
    report = check(build.simple_move(panda))
    assert report.ok, texts(report)
    assert report.solutions[0].collision_checks > report.solutions[0].waypoints


def test_a_pick_sequence_passes(panda):
    report = check(build.pick(panda))
    assert report.ok, texts(report)
    summary = report.solutions[0]
    assert (summary.trajectory_segments, summary.scene_changes) == (4, 3)


def test_a_gap_between_segments_is_found(panda):
    data, segments = corrupted(build.pick(panda))
    lift = segments[3]
    for point in lift["points"]:
        point["positions"][1] += 0.05
    report = check(data)
    gaps = [f for f in report.findings if f.kind == "continuity"]
    assert [str(f) for f in gaps] == [
        "solution 0, segment 3 'pick/lift object' t=0s: does not start at the end of the "
        "previous motion: panda_joint2 by +0.05 rad (tolerance 1e-06)",
        "solution 0, segment 4 'move to place' t=0s: does not start at the end of the "
        "previous motion: panda_joint2 by -0.05 rad (tolerance 1e-06)",
    ]


def test_the_first_motion_must_start_at_the_start_state(panda):
    data, _ = corrupted(build.simple_move(panda))
    data["start"]["positions"][0] = 0.1
    report = check(data)
    assert texts(report) == [
        "solution 0, segment 0 'move to goal' t=0s: does not start at start.positions: "
        "panda_joint1 by -0.1 rad (tolerance 1e-06)"
    ]


def test_a_solution_with_its_own_start_is_replayed_from_it(panda):
    # A task beginning at a fixed_state: the file's start is elsewhere, the solution
    # records where it starts.
    data, _ = corrupted(build.simple_move(panda))
    data["solutions"][0]["start"] = {"positions": list(data["start"]["positions"])}
    data["start"]["positions"][0] = 0.1
    report = check(data)
    assert report.ok, texts(report)
    data["solutions"][0]["start"]["positions"][0] = 0.2
    assert texts(check(data)) == [
        "solution 0, segment 0 'move to goal' t=0s: does not start at start.positions: "
        "panda_joint1 by -0.2 rad (tolerance 1e-06)"
    ]


def test_a_solution_start_of_the_wrong_size_is_refused(panda):
    data, _ = corrupted(build.simple_move(panda))
    data["solutions"][0]["start"] = {"positions": [0.0]}
    with pytest.raises(ConfigError, match=r"solutions\[0\]\.start\.positions"):
        parse_solution(data)


def test_a_waypoint_outside_the_position_limits_is_found(panda):
    data, segments = corrupted(build.simple_move(panda))
    point = segments[0]["points"][10]
    point["positions"][3] = 0.0  # panda_joint4: upper limit -0.0698
    report = check(data)
    limits = [f for f in report.findings if f.kind == "position_limit"]
    assert len(limits) == 1
    assert limits[0].time == pytest.approx(point["t"])
    assert limits[0].message == "panda_joint4 = 0 rad is above its upper limit -0.0698 rad"


def test_a_stored_velocity_over_the_limit_is_found(panda):
    data, segments = corrupted(build.simple_move(panda))
    segments[0]["points"][20]["velocities"][4] = 2.9  # panda_joint5, limit 2.61 rad/s
    report = check(data)
    velocity = [f for f in report.findings if f.kind == "velocity_limit"]
    assert [f.message for f in velocity] == [
        "velocity of panda_joint5 2.9 rad/s exceeds limit 2.61 rad/s (+1% margin)"
    ]


def test_a_motion_too_fast_for_its_positions_is_found_despite_its_stored_velocities(panda):
    data, segments = corrupted(build.simple_move(panda))
    for point in segments[0]["points"]:
        point["t"] *= 0.25  # four times as fast; stored velocities unchanged
    data["solutions"][0]["duration_s"] *= 0.25
    report = check(data)
    velocity = [f for f in report.findings if f.kind == "velocity_limit"]
    assert velocity and all("mean from the positions" in f.message for f in velocity)
    assert any(f.kind == "acceleration_limit" for f in report.findings)


def test_a_trajectory_through_the_table_is_found(panda):
    report = check(build.through_table(panda))
    collisions = [f for f in report.findings if f.kind == "collision"]
    assert "panda_hand collides with table" in [f.message for f in collisions]
    assert all(f.segment == 0 and f.stage == "move down" for f in collisions)
    first = min(f.time for f in collisions if f.time is not None)
    assert 0.0 < first < report.solutions[0].duration_s


def test_a_collision_only_between_waypoints_is_found(panda):
    document = build.past_a_post(panda)
    segment = document.solutions[0].segments[0]
    assert len(segment.points) == 3
    waypoint_times = [p.t for p in segment.points]
    report = check(document)
    collisions = [f for f in report.findings if f.kind == "collision"]
    assert "panda_hand collides with post" in [f.message for f in collisions]
    assert all(f.time is not None and f.time not in waypoint_times for f in collisions)
    assert all(0.0 < f.time < waypoint_times[1] for f in collisions if f.time is not None)


def test_an_attached_object_hitting_an_obstacle_is_found(panda):
    report = check(build.pick(panda, obstacle=True))
    assert [(f.segment, f.stage, f.message) for f in report.findings] == [
        (4, "move to place", "object (held by panda_hand) collides with obstacle")
    ]


def test_a_hand_touching_the_object_without_allowed_collisions_is_found(panda):
    report = check(build.pick(panda, allow=False))
    close = [str(f) for f in report.findings if f.segment == 0]
    assert len(close) == 2
    assert close[0].startswith("solution 0, segment 0 'pick/close hand' t=")
    assert close[0].endswith(": panda_leftfinger collides with object")
    assert close[1].endswith(": panda_rightfinger collides with object")


def test_a_release_pose_that_the_gripper_does_not_hold_is_found(panda):
    data, segments = corrupted(build.pick(panda))
    segments[5]["scene_change"]["pose"]["xyz"][2] += 0.01
    report = check(data)
    assert len(report.findings) == 1
    finding = report.findings[0]
    assert (finding.kind, finding.segment) == ("attached_object", 5)
    assert finding.message.startswith("detach: 'object' is at [")
    assert "off by 0.01 m, 0 rad" in finding.message


def test_a_grasp_pose_that_differs_from_the_scene_is_found(panda):
    data, segments = corrupted(build.pick(panda))
    segments[2]["scene_change"]["pose"] = {"frame": "table", "xyz": [0.0, 0.0, 0.5]}
    report = check(data)
    assert [f.kind for f in report.findings] == ["attached_object"]
    assert report.findings[0].message.startswith("attach: 'object' is at [")


def test_a_solution_that_does_not_end_at_rest_is_found(panda):
    data, segments = corrupted(build.simple_move(panda))
    segments[0]["points"][-1]["velocities"][0] = 0.2
    report = check(data)
    # The stored end velocity also disagrees with the positions.
    assert [f.kind for f in report.findings] == ["derivatives", "continuity"]
    assert texts(report)[1:] == [
        "solution 0: velocity of panda_joint1 jumps from 0.2 to 0 rad/s at the end of the "
        "solution (it must end at rest)"
    ]


def test_times_that_do_not_increase_are_found(panda):
    data, segments = corrupted(build.simple_move(panda))
    points = segments[0]["points"]
    points[5]["t"] = points[4]["t"]
    report = check(data)
    timing = [f for f in report.findings if f.kind == "timing"]
    assert len(timing) == 1
    assert timing[0].message.startswith("times are not strictly increasing: point 5 at t=")


def test_a_wrong_duration_is_found(panda):
    data, _ = corrupted(build.simple_move(panda))
    data["solutions"][0]["duration_s"] += 1.0
    assert [f.kind for f in check(data).findings] == ["duration"]


def test_a_scene_change_naming_an_unknown_object_is_found(panda):
    data, segments = corrupted(build.pick(panda))
    segments[2]["scene_change"]["attach"] = "objet"
    report = check(data)
    attach = [f for f in report.findings if f.segment == 2]
    assert attach[0].kind == "scene_change"
    assert attach[0].message == "attach failed: unknown object 'objet' (did you mean 'object'?)"


def test_objects_added_moved_and_removed_are_replayed(panda):
    data, segments = corrupted(build.simple_move(panda))
    away = {"box": [0.1, 0.1, 0.1], "pose": {"frame": "world", "xyz": [-0.5, 0.0, 0.05]}}
    at_hand = {"box": {"frame": "panda_hand_tcp", "xyz": [0.0, 0.0, 0.0]}}
    segments[:0] = [
        {"stage": "add", "scene_change": {"add_object": {"box": away}}},
        {"stage": "move", "scene_change": {"move_object": at_hand}},
        {"stage": "remove", "scene_change": {"remove_object": "box"}},
    ]
    report = check(data)
    assert {(f.segment, f.kind) for f in report.findings} == {(1, "collision")}
    assert "panda_leftfinger collides with box" in [f.message for f in report.findings]
    del segments[1]
    assert check(data).ok


@pytest.mark.parametrize("stages", [("edit", "edit"), ("add", "allow")])
def test_one_stages_scene_changes_are_checked_after_the_last(panda, stages):
    # An object added inside the hand and allowed to touch it: within one stage one edit
    # (MoveIt applies a scene diff at once); across two stages the first scene collides.
    data, segments = corrupted(build.simple_move(panda))
    at_hand = {"box": [0.02, 0.02, 0.02], "pose": {"frame": "panda_hand_tcp", "xyz": [0, 0, 0]}}
    pairs = [["box", link] for link in build.HAND_LINKS]
    segments[:0] = [
        {"stage": stages[0], "scene_change": {"add_object": {"box": at_hand}}},
        {"stage": stages[1], "scene_change": {"allow_collisions": pairs}},
    ]
    report = check(data)
    if stages[0] == stages[1]:
        assert report.ok, texts(report)
    else:
        assert {(f.segment, f.kind) for f in report.findings} == {(0, "collision")}


def test_a_stated_cartesian_speed_limit_is_verified(panda):
    import numpy as np

    data, segments = corrupted(build.simple_move(panda))
    # the hand's peak speed between waypoints, by FK, independently of the check
    robot_q = panda.state("ready")
    idx = [panda.joint_index(n) for n in segments[0]["joint_names"]]
    xyz, times = [], []
    for point in segments[0]["points"]:
        robot_q[idx] = point["positions"]
        xyz.append(panda.fk(robot_q, "panda_hand").translation)
        times.append(point["t"])
    peak = float((np.linalg.norm(np.diff(xyz, axis=0), axis=1) / np.diff(times)).max())
    segments[0]["cartesian_speed_limit"] = {"link": "panda_hand", "max_speed": peak * 1.005}
    assert check(data).ok
    segments[0]["cartesian_speed_limit"] = {"link": "panda_hand", "max_speed": peak / 1.02}
    [finding] = check(data).findings
    assert finding.kind == "cartesian_speed"
    assert finding.message.startswith("panda_hand moves at ")
    assert f"over its limit {peak / 1.02:g} m/s (+1%)" in finding.message


def test_a_toppra_timed_motion_passes_and_twice_as_fast_does_not(panda):
    import numpy as np

    from taskc.record.solution_file import TrajectorySegment
    from taskc.robot.trajectory import JointTrajectory
    from taskc.timing import time_parameterize

    start, goal = build.move_states(panda)
    first, last = build.arm_values(panda, start), build.arm_values(panda, goal)
    bend = (first + last) / 2 + np.array([0.2, -0.1, 0.0, 0.1, 0.0, 0.0, 0.0])
    idx = [panda.joint_index(n) for n in build.ARM]
    timed = time_parameterize(
        JointTrajectory(build.ARM, np.vstack([first, bend, last])),
        panda.velocity_limits[idx],
        panda.acceleration_limits[idx],
        sample_dt=0.01,
    )
    assert timed.success, timed.comment
    segment = TrajectorySegment.from_trajectory("move", timed.trajectory)
    report = check(build.document(panda, build.table_scene(panda), start, [segment]))
    assert report.ok, texts(report)
    traj = timed.trajectory
    fast = TrajectorySegment.from_arrays(
        "move",
        build.ARM,
        traj.times / 2,
        traj.positions,
        traj.velocities * 2,
        traj.accelerations * 4,
    )
    report = check(build.document(panda, build.table_scene(panda), start, [fast]))
    kinds = {f.kind for f in report.findings}
    assert kinds == {"velocity_limit", "acceleration_limit"}
