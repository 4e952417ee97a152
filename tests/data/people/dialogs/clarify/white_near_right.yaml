version: 1
description: "answer by near and right"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the white mug"
    expect: {"asks": true}
  - user: "the one by the teddy bear"
    expect: {"picks": 2}
