serial: pick
stages:
  - move_to: open hand
    plannr: sampling
    goal: open
