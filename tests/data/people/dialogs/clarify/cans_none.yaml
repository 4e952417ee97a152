version: 1
description: "person declines"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up a can"
    expect: {"asks": true}
  - user: "none of them, forget it"
    expect: {"after": {"held": null, "unmoved": [1, 2, 3, 4, 5]}}
