version: 1
description: "person declines"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the white mug"
    expect: {"asks": true}
  - user: "none of them, stop"
    expect: {"after": {"held": null, "unmoved": [1, 2, 3, 5]}}
