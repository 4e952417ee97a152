version: 1
description: "four white mugs, answer by label"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the white mug"
    expect: {"asks": true}
  - user: "the mom one lol"
    expect: {"picks": 2}
