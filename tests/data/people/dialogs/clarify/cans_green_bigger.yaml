version: 1
description: "two green cans, answer by size"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the green can"
    expect: {"asks": true}
  - user: "the bigger one"
    expect: {"picks": 3}
