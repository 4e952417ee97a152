version: 1
description: "person declines"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red block"
    expect: {"asks": true}
  - user: "nah none of them, forget it"
    expect: {"after": {"held": null, "unmoved": [1, 3, 4, 7]}}
