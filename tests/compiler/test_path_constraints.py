"""Position and joint path constraints in a task file: compiled, planned and kept."""

from __future__ import annotations

from itertools import pairwise
from pathlib import Path

import numpy as np

from taskc.compiler.build import compile_task
from taskc.robot import load_robot
from taskc.spec import load_task

TASK = """\
task: constrained transit
robot: panda
start: [ready, open]
planners:
  sampling: {ompl: RRTConnect}
stages:
  - current_state: start
  - move_to: sideways
    planner: sampling
    group: panda_arm
    timeout: 10
    goal: {named: ready, joints: {panda_joint1: 0.9, panda_joint4: -2.2}}
    path_constraints:
      position:
        link: panda_hand
        target_point_offset: [0, 0, 0.1034]
        box: [0.5, 1.0, 0.3]
        xyz: [0.3, 0.25, 0.5]
      joint:
        - {joint: panda_joint4, position: -2.3, tolerance_above: 0.15, tolerance_below: 0.15}
"""


def test_position_and_joint_constraints_from_a_task_file_hold_at_every_state(tmp_path: Path):
    path = tmp_path / "task.yaml"
    path.write_text(TASK)
    compiled = compile_task(load_task(path))
    assert compiled.task.plan(), compiled.task.explain_failure()
    robot = load_robot("panda")
    solution = compiled.task.solutions[0]
    (motion,) = [s for s in solution.sub_trajectories() if s.trajectory is not None]
    start = np.asarray(motion.start.scene.q, dtype=float)
    columns = [robot.joint_index(n) for n in motion.trajectory.joint_names]
    j4 = robot.joint_index("panda_joint4")
    for a, b in pairwise(motion.trajectory.positions):
        for f in np.linspace(0.0, 1.0, 11):
            q = start.copy()
            q[columns] = a + f * (b - a)
            tcp = robot.fk(q, "panda_hand").act(np.array([0.0, 0.0, 0.1034]))
            assert np.all(np.abs(tcp - [0.3, 0.25, 0.5]) <= np.array([0.25, 0.5, 0.15]) + 1e-9)
            assert -2.45 - 1e-9 <= q[j4] <= -2.15 + 1e-9
