version: 1
description: "four mugs, person gives up"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "never mind"
    expect: {"after": {"held": null, "unmoved": [1, 2, 3, 4]}}
