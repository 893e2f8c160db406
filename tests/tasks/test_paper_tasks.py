"""The paper's tasks and MTC's pick and place, planned through ``taskc plan`` and checked.

Every task file here validates, plans (exit 0) and its solution.json passes the
independent replay of ``taskc check``. On top: the template version of pick and
place gives the same solutions as the hand-written one; the bimodal pick finds
solutions with both of Baxter's arms, ranked together; the pour keeps the bottle
upright on its constrained transits and moves the bottle's tip through the
pouring waypoints (both from solution.json by forward kinematics); the same seed
gives the same bytes; and the failure paths (unreachable object, tiny timeout)
exit 3 with an explanation.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
import pytest
import yaml
from typer.testing import CliRunner, Result

from taskc.check import check_solution_file
from taskc.cli.app import app
from taskc.compiler.robot_names import config_path
from taskc.robot import load_robot
from taskc.robot.model import RobotModel

TASKS = Path(__file__).resolve().parents[2] / "tasks"
PICK_PLACE = TASKS / "pick_place.yaml"
TEMPLATES = TASKS / "pick_place_templates.yaml"
BIMANUAL = TASKS / "bimanual_pick.yaml"
POUR = TASKS / "pour.yaml"
SCHEMA_COMMENT = "# yaml-language-server: $schema=../schemas/task.schema.json"
MAIN = "import sys; from taskc.cli.app import main; sys.argv[0] = 'taskc'; main()"

#: Largest tilt of the bottle's axis from vertical on the upright transits (rad): the
#: constraint allows 0.2 rad about x and about y; the timed trajectory may add a little.
UPRIGHT_TILT = 0.2 * np.sqrt(2.0) + 0.02
#: How close the tip must pass to each pouring waypoint (m, rad).
TIP_POSITION_TOLERANCE = 5e-3
TIP_ROTATION_TOLERANCE = 0.03


# -- helpers ---------------------------------------------------------------------------------


def run(*args: str | Path) -> Result:
    """``taskc ARGS`` in this process."""
    return CliRunner().invoke(app, [str(a) for a in args])


def plan(task: Path, out: Path, *extra: str | Path) -> Result:
    """``taskc plan TASK --out OUT --no-record EXTRA``."""
    return run("plan", task, "--out", out, "--no-record", *extra)


def solutions_of(out: Path) -> dict[str, Any]:
    """The parsed solution.json in ``out``."""
    data: dict[str, Any] = json.loads((out / "solution.json").read_text())
    return data


def assert_checked(out: Path) -> None:
    """``taskc check`` passes on the solution file in ``out`` (and the library agrees)."""
    result = run("check", out / "solution.json")
    assert result.exit_code == 0, result.output
    report = check_solution_file(out / "solution.json")
    assert report.ok, report


def motions(solution: dict[str, Any]) -> list[dict[str, Any]]:
    """The trajectory segments of a solution, in order (scene changes left out)."""
    return [segment for segment in solution["segments"] if "points" in segment]


def arm_of(solution: dict[str, Any]) -> str:
    """``left``/``right``: which pick of the bimodal task the solution went through."""
    arms = {
        side
        for segment in solution["segments"]
        for side in ("left", "right")
        if f"/{side} pick/" in f"/{segment['stage']}"
    }
    assert len(arms) == 1, arms
    return arms.pop()


def without_timing(text: str) -> str:
    """solution.json text with the values of the timing fields blanked."""
    return re.sub(r'"(planning_time_s|time_s)": [-+0-9.eE]+', r'"\1": 0', text)


def variant(source: Path, directory: Path, replacements: dict[str, str]) -> Path:
    """A copy of a task file in ``directory`` with text replaced (each must occur)."""
    text = source.read_text()
    for old, new in replacements.items():
        assert old in text, old
        text = text.replace(old, new)
    target = directory / source.name
    target.write_text(text.replace("../schemas/", f"{source.parents[1]}/schemas/"))
    return target


class Replay:
    """Robot states along a solution of solution.json, for forward kinematics.

    Args:
        document: The parsed solution.json.
        robot: The robot it was planned for.
    """

    def __init__(self, document: dict[str, Any], robot: RobotModel) -> None:
        self.robot = robot
        self.names = list(document["joint_names"])
        self.start = np.array(document["start"]["positions"], dtype=float)

    def states(self, base: np.ndarray, segment: dict[str, Any]) -> list[np.ndarray]:
        """Full state vectors at every point of a trajectory segment."""
        columns = [self.robot.joint_names.index(n) for n in segment["joint_names"]]
        out = []
        for point in segment["points"]:
            q = base.copy()
            q[columns] = point["positions"]
            out.append(q)
        return out

    def walk(self, solution: dict[str, Any]) -> list[tuple[dict[str, Any], list[np.ndarray]]]:
        """Each segment with the full states along it (one state for a scene change)."""
        q = np.zeros(self.robot.nq)
        q[[self.robot.joint_names.index(n) for n in self.names]] = self.start
        out = []
        for segment in solution["segments"]:
            if "points" in segment:
                states = self.states(q, segment)
                q = states[-1]
            else:
                states = [q]
            out.append((segment, states))
        return out


def se3(pose: dict[str, Any]) -> pin.SE3:
    """A world pose ``{frame: world, xyz, quat}`` of solution.json."""
    assert pose.get("frame", "world") == "world"
    return pin.XYZQUATToSE3(np.array([*pose["xyz"], *pose["quat"]], dtype=float))


# -- every task file validates and plans -------------------------------------------------------


@pytest.mark.parametrize("task", [PICK_PLACE, TEMPLATES, BIMANUAL, POUR], ids=lambda p: p.stem)
def test_task_file_has_the_schema_comment_and_validates(task: Path) -> None:
    assert task.read_text().splitlines()[0] == SCHEMA_COMMENT
    result = run("validate", task)
    assert result.exit_code == 0, result.output


@pytest.mark.slow
@pytest.mark.parametrize(
    ("task", "count"),
    [(PICK_PLACE, 3), (TEMPLATES, 2), (BIMANUAL, 3), (POUR, 1)],
    ids=lambda v: v.stem if isinstance(v, Path) else str(v),
)
def test_task_plans_and_its_solutions_pass_the_check(
    task: Path, count: int, tmp_path: Path
) -> None:
    result = plan(task, tmp_path, "--max-solutions", str(count), "--seed", "1")
    assert result.exit_code == 0, result.output
    document = solutions_of(tmp_path)
    assert len(document["solutions"]) == count
    costs = [s["cost"] for s in document["solutions"]]
    assert costs == sorted(costs)
    assert_checked(tmp_path)


# -- pick and place: the template version gives the same solutions ------------------------------


#: Both pick-and-place files, trimmed alike so that an exhaustive search is quick: 4 grasp
#: angles instead of 24, 2 IK solutions per grasp instead of 8.
TRIM = {
    "angle_delta: 0.2617993877991494": "angle_delta: 1.5707963267948966",
    "max_ik_solutions: 8": "max_ik_solutions: 2",
}


@pytest.mark.slow
def test_templates_version_gives_the_same_solutions(tmp_path: Path) -> None:
    """Same seed, exhaustive search: the same costs and trajectories, motion by motion.

    Every random draw derives from the seed and the planning problem (IK target
    and seed state, start and goal states), not from the stage's name, so the
    template stages plan exactly as the written-out ones. With --max-solutions
    the first N found may differ: the templates nest the stages one container
    deeper, which changes the order the scheduler visits states in.
    """
    outs = {}
    for task in (PICK_PLACE, TEMPLATES):
        directory = tmp_path / task.stem
        directory.mkdir()
        trimmed = variant(task, directory, TRIM)
        result = plan(trimmed, directory / "out", "--max-solutions", "0", "--seed", "5")
        assert result.exit_code == 0, result.output
        outs[task.stem] = solutions_of(directory / "out")["solutions"]
    written, templated = outs[PICK_PLACE.stem], outs[TEMPLATES.stem]
    assert len(written) >= 10
    # totals are summed in another order (one container deeper): equal to rounding
    assert [s["cost"] for s in written] == pytest.approx([s["cost"] for s in templated], rel=1e-12)
    for a, b in zip(written, templated, strict=True):
        ma, mb = motions(a), motions(b)
        assert [m["points"] for m in ma] == [m["points"] for m in mb]
        assert [m["cost"] for m in ma] == [m["cost"] for m in mb]
        # the motions are the same stages, named as MTC's templates name them
        assert [m["stage"].rsplit("/", 1)[-1] for m in mb] == [
            "open hand",
            "move to pick",
            "approach object",
            "close gripper",
            "lift object",
            "move to place",
            "place object",
            "open gripper",
            "retract",
            "move home",
        ]


# -- bimodal pick: both arms, ranked together ------------------------------------------------------


@pytest.mark.slow
def test_bimanual_pick_finds_both_arms_ranked_together(tmp_path: Path) -> None:
    result = plan(BIMANUAL, tmp_path, "--seed", "0")  # exhaustive (max_solutions: 0)
    assert result.exit_code == 0, result.output
    solutions = solutions_of(tmp_path)["solutions"]
    arms = [arm_of(s) for s in solutions]
    assert {"left", "right"} <= set(arms), arms
    assert arms.count("left") >= 5 and arms.count("right") >= 5, arms
    costs = [s["cost"] for s in solutions]
    assert costs == sorted(costs)
    # interleaved in one ranking, not one arm's solutions after the other's
    first_left, first_right = arms.index("left"), arms.index("right")
    assert max(first_left, first_right) < len(arms) // 2
    for solution in solutions:
        arm = arm_of(solution)
        for motion in motions(solution):
            moved = {name.split("_")[0] for name in motion["joint_names"]}
            assert moved <= {arm, arm[0]}, (motion["stage"], motion["joint_names"])
    assert_checked(tmp_path)


# -- pour: upright transits, the tip through the waypoints ---------------------------------------


@pytest.fixture(scope="module")
def pour_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("pour")
    result = plan(POUR, out, "--max-solutions", "1", "--seed", "2")
    assert result.exit_code == 0, result.output
    return out


def _pour_spec() -> dict[str, Any]:
    spec: dict[str, Any] = yaml.safe_load(POUR.read_text())
    return spec


def _stage(spec: dict[str, Any], kind: str, name: str) -> dict[str, Any]:
    for stage in spec["stages"]:
        if stage.get(kind) == name:
            return dict(stage)
    raise AssertionError(f"no {kind} '{name}' in {POUR.name}")


def _bottle_poses(document: dict[str, Any]) -> list[tuple[dict[str, Any], list[pin.SE3]]]:
    """Each segment of the best solution with the bottle's world poses along it.

    The bottle's pose relative to tool0 is taken at the attach event (its pose
    there and the robot's state then); None-free only between attach and detach.
    """
    robot = load_robot(config_path("ur5", "."))
    replay = Replay(document, robot)
    held: pin.SE3 | None = None
    out = []
    for segment, states in replay.walk(document["solutions"][0]):
        change = segment.get("scene_change", {})
        if change.get("attach") == "bottle":
            link = change["link"]
            held = robot.fk(states[0], link).inverse() * se3(change["pose"])
            held_link = link
        if change.get("detach") == "bottle":
            held = None
        if held is not None and "points" in segment:
            out.append((segment, [robot.fk(q, held_link) * held for q in states]))
        else:
            out.append((segment, []))
    return out


@pytest.mark.slow
def test_pour_solution_passes_the_check(pour_run: Path) -> None:
    assert_checked(pour_run)
    stages = [s["stage"] for s in solutions_of(pour_run)["solutions"][0]["segments"]]
    for name in ("move to pouring start", "pouring", "move to place", "place bottle/retract"):
        assert name in stages, stages


@pytest.mark.slow
def test_pour_keeps_the_bottle_upright_on_the_constrained_transits(pour_run: Path) -> None:
    spec = _pour_spec()
    constrained = [
        s["connect"] for s in spec["stages"] if "connect" in s and "path_constraints" in s
    ]
    assert constrained == ["move to pouring start", "move to place"]
    checked = 0
    for segment, poses in _bottle_poses(solutions_of(pour_run)):
        if segment["stage"] not in constrained:
            continue
        assert len(poses) >= 2, segment["stage"]
        tilts = [float(np.arccos(np.clip(p.rotation[2, 2], -1.0, 1.0))) for p in poses]
        assert max(tilts) <= UPRIGHT_TILT, (segment["stage"], max(tilts))
        checked += 1
    assert checked == 2


@pytest.mark.slow
def test_pour_moves_the_tip_through_the_waypoints(pour_run: Path) -> None:
    spec = _pour_spec()
    document = solutions_of(pour_run)
    glass = se3(document["scene"]["objects"]["glass"]["pose"])
    ik = _stage(spec, "compute_ik", "pouring start IK")
    pour = _stage(spec, "move_along", "pouring")
    assert pour["frame"] == "glass"
    assert pour["ik_frame"] == "bottle/tip"
    tip_offset = document["scene"]["objects"]["bottle"]["subframes"]["tip"]["xyz"]
    tip = pin.SE3(np.eye(3), np.array(tip_offset, dtype=float))
    waypoints = [ik["stage"]["pose"], *pour["waypoints"]]
    targets = [
        glass * pin.SE3(pin.rpy.rpyToMatrix(*w.get("rpy", [0, 0, 0])), np.array(w["xyz"]))
        for w in waypoints
    ]
    [poses] = [p for s, p in _bottle_poses(document) if s["stage"] == "pouring"]
    tips = [pose * tip for pose in poses]
    # the pouring starts at the pose "bottle above glass" generated
    assert np.linalg.norm(tips[0].translation - targets[0].translation) < TIP_POSITION_TOLERANCE
    last = 0
    for k, target in enumerate(targets):
        # the first pass within tolerance after the previous waypoint's (the pour
        # returns through its first waypoint, so order matters)
        hits = [
            i
            for i in range(last, len(tips))
            if np.linalg.norm(tips[i].translation - target.translation) < TIP_POSITION_TOLERANCE
            and np.linalg.norm(pin.log3(tips[i].rotation.T @ target.rotation))
            < TIP_ROTATION_TOLERANCE
        ]
        assert hits, f"waypoint {k} not reached in order"
        last = hits[0]
    # and it tilts the bottle: the tip's z axis turns 2 rad from vertical
    tilt = max(float(np.arccos(np.clip(t.rotation[2, 2], -1, 1))) for t in tips)
    assert tilt == pytest.approx(2.0, abs=0.05)


# -- determinism ---------------------------------------------------------------------------------


def _subprocess_plan(task: Path, out: Path, hash_seed: str, *extra: str) -> None:
    env = {**os.environ, "PYTHONHASHSEED": hash_seed}
    args = [sys.executable, "-c", MAIN, "plan", str(task), "--out", str(out), "--no-record"]
    done = subprocess.run([*args, *extra], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr + done.stdout


@pytest.mark.slow
def test_same_seed_gives_byte_identical_solution_files(tmp_path: Path) -> None:
    """Two processes (different hash seeds), --seed 7: the same bytes but the timing."""
    texts = []
    for k, hash_seed in enumerate(("1", "2")):
        out = tmp_path / f"run{k}"
        _subprocess_plan(PICK_PLACE, out, hash_seed, "--seed", "7", "--max-solutions", "4")
        texts.append((out / "solution.json").read_text())
    assert texts[0] != without_timing(texts[0])  # the timing fields are there...
    assert without_timing(texts[0]) == without_timing(texts[1])  # ...and all else is equal
    other = tmp_path / "seed8"
    _subprocess_plan(PICK_PLACE, other, "1", "--seed", "8", "--max-solutions", "4")
    assert without_timing((other / "solution.json").read_text()) != without_timing(texts[0])


# -- failure paths -------------------------------------------------------------------------------


@pytest.mark.slow
def test_object_out_of_reach_exits_3_naming_the_failing_stage(tmp_path: Path) -> None:
    far = variant(
        PICK_PLACE,
        tmp_path,
        {
            "xyz: [0.5, -0.25, -0.05]": "xyz: [1.5, -0.25, -0.05]",  # the table
            "xyz: [0.5, -0.25, 0.125]": "xyz: [1.5, -0.25, 0.125]",  # the object on it
        },
    )
    assert run("validate", far).exit_code == 0
    result = plan(far, tmp_path / "out")
    assert result.exit_code == 3, result.output
    assert "no solution" in result.output
    explanation = result.output.split("Failing stage:", 1)[1]
    assert "pick object/grasp pose IK" in explanation
    assert "(0/24)" in explanation  # none of the 24 grasp poses
    assert "angle 0: no IK found" in explanation  # the stage's own comments
    document = solutions_of(tmp_path / "out")
    assert document["solutions"] == []


@pytest.mark.slow
def test_tiny_timeout_returns_quickly(tmp_path: Path) -> None:
    result = plan(PICK_PLACE, tmp_path, "--timeout", "0.01")
    assert result.exit_code in (0, 3), result.output
    document = solutions_of(tmp_path)
    # the search stops at its deadline (compiling and writing are not planning time)
    assert document["statistics"]["planning_time_s"] < 1.0
    if result.exit_code == 3:
        assert "no solution (timed out)" in result.output
        assert "give it more time" in result.output
