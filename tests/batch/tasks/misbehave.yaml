# A testbot task whose 'misbehave' stage raises, hangs or exits as the parameter says.
parameters:
  mode: ok
task: misbehave
robot: testbot
plugins: [tests.batch.misbehave_stage]
start: home
stages:
  - current_state: current state
  - misbehave: maybe
    mode: $mode
