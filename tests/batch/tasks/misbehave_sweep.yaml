# One variant per way of misbehaving.
task: misbehave.yaml
seed: 1
timeout: 2
variants:
  - {mode: ok}
  - {mode: raise}
  - {mode: hang}
  - {mode: exit}
  - {mode: ok}
