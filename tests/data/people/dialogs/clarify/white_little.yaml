version: 1
description: "four white mugs, answer small"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab a white mug"
    expect: {"asks": true}
  - user: "the little one"
    expect: {"picks": 3}
