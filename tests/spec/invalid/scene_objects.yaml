# expect: 10:8: scene.objects.a: an object needs a shape: one of box, cylinder, sphere, mesh
# expect: 11:39: scene.objects.b.sphere: an object has one shape, got box and sphere
# expect: 12:20: scene.objects.c.box[1]: must be greater than 0, got -0.1
# expect: 13:19: scene.objects.d.cylinder: missing required key 'height'
# scene objects need exactly one valid shape
task: t
robot: panda
scene:
  objects:
    a: {pose: {xyz: [0, 0, 0]}}
    b: {box: [0.1, 0.1, 0.1], sphere: {radius: 0.1}}
    c: {box: [0.1, -0.1, 0.1]}
    d: {cylinder: {radius: 0.1}}
stages:
  - current_state: start
