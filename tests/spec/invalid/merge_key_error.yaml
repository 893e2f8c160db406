# expect: 6:31: stages[1].planer: unknown key 'planer' (did you mean 'planner'?)
# expect: 9:5: stages[1]: missing required key 'planner'
# errors in merged anchors point at the anchor
task: t
robot: panda
x-common: &hand {group: hand, planer: sampling}
stages:
  - current_state: start
  - move_to: open
    <<: *hand
    goal: open
