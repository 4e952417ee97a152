version: 1
description: "four white mugs, answer by size"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "get the white mug"
    expect: {"asks": true}
  - user: "biggest"
    expect: {"picks": 5}
