version: 1
description: "two red cans, answer with my right"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red can"
    expect: {"asks": true}
  - user: "the one on my right"
    expect: {"picks": 2}
