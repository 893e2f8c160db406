# expect: 3:1: expected a mapping, got a list
# the document must be a mapping
- task: t
- robot: panda
