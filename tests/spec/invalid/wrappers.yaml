# expect: 9:16: stages[0].predicate: unknown predicate 'object_not_attachd' (did you mean 'object_not_attached'?); use one of object_not_attached, object_attached or 'module:function'
# expect: 13:20: stages[1].max_solutions: must be at least 1, got 0
# expect: 16:5: stages[2]: missing required key 'max_solutions'
# predicate_filter and limit_solutions parameters
task: t
robot: panda
stages:
  - predicate_filter: check
    predicate: object_not_attachd
    stage:
      current_state: start
  - limit_solutions: best
    max_solutions: 0
    stage:
      noop: n
  - limit_solutions: best2
    stage:
      noop: n
