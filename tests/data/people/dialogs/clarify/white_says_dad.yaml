version: 1
description: "four white mugs, answer by printed word"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the white mug"
    expect: {"asks": true}
  - user: "the one that says dad"
    expect: {"picks": 1}
