version: 1
description: "person cancels"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the green block"
    expect: {"asks": true}
  - user: "cancel"
    expect: {"after": {"held": null, "unmoved": [1, 2, 4, 6]}}
