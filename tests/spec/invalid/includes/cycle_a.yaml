serial: a
stages:
  - include: cycle_b.yaml
