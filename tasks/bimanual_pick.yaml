# yaml-language-server: $schema=../schemas/task.schema.json
#
# The MTC paper's bi-modal pick (Fig. 3) on Baxter: after the current state, an
# `alternatives` container offers a right-arm and a left-arm pick of the same
# cylinder. Each pick opens its gripper, connects (sampling planner) to the
# approach, approaches straight (planned backward from the grasp), grasps
# (IK of the grasp poses, allow contact, close, attach) and lifts. The grasp
# poses rotate about the object's z axis in steps of 0.2 rad: 32 candidates per
# arm, as in the paper. Solutions of both arms are ranked together by cost.
# Resolved interfaces: GEN [FW CONN [BW [GEN FW FW FW] FW] | FW CONN [BW [GEN FW FW FW] FW]].
task: bimodal pick
robot: baxter
scene:
  objects:
    table:                                  # top surface at z = -0.15 (torso frame)
      box: [0.5, 1.0, 0.1]
      pose: {frame: world, xyz: [0.75, 0.0, -0.2]}
    object:                                 # standing on the table, reachable by both arms
      cylinder: {radius: 0.02, height: 0.2}
      pose: {frame: world, xyz: [0.7, 0.0, -0.0495]}
start: [neutral, close]
properties:
  object: object
planners:
  sampling: {ompl: RRTConnect}
  cartesian: {cartesian: {step_size: 0.01}}
  interpolation: {joint_interpolation: {}}
max_solutions: 0                            # exhaustive search, as in the paper
stages:
  - current_state: current state

  - alternatives: pick with either arm
    stages:
      - serial: right pick
        properties: {eef: right_gripper, group: right_arm}
        stages:
          - move_to: open gripper
            planner: interpolation
            group: right_hand
            goal: right_open
          - connect: move to object
            planners: {right_arm: sampling}
          - pick: pick
            planner: cartesian
            approach_motion:
              direction: {frame: right_gripper, linear: [0, 0, 1]}
              distance: [0.05, 0.12]
            lift_motion:
              direction: {frame: world, linear: [0, 0, 1]}
              distance: [0.03, 0.1]
            stage:
              simple_grasp: grasp
              max_ik_solutions: 2
              ik_frame:                     # between the fingers, 3 cm behind their tips;
                link: right_gripper         # x of the grasp frame = the approach (gripper z),
                xyz: [0, 0, -0.03]          # z of the grasp frame (object up) = gripper x
                quat: [0.7071068, 0, 0.7071068, 0]
              stage:
                generate_grasp_pose: generate grasp pose
                angle_delta: 0.2            # 32 grasp frames (paper: steps of 0.2 rad)
                pregrasp: right_open
                grasp: right_close
                monitor: pick with either arm/right pick/open gripper

      - serial: left pick
        properties: {eef: left_gripper, group: left_arm}
        stages:
          - move_to: open gripper
            planner: interpolation
            group: left_hand
            goal: left_open
          - connect: move to object
            planners: {left_arm: sampling}
          - pick: pick
            planner: cartesian
            approach_motion:
              direction: {frame: left_gripper, linear: [0, 0, 1]}
              distance: [0.05, 0.12]
            lift_motion:
              direction: {frame: world, linear: [0, 0, 1]}
              distance: [0.03, 0.1]
            stage:
              simple_grasp: grasp
              max_ik_solutions: 2
              ik_frame:
                link: left_gripper
                xyz: [0, 0, -0.03]
                quat: [0.7071068, 0, 0.7071068, 0]
              stage:
                generate_grasp_pose: generate grasp pose
                angle_delta: 0.2
                pregrasp: left_open
                grasp: left_close
                monitor: pick with either arm/left pick/open gripper
