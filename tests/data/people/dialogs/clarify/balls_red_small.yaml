version: 1
description: "two red balls, answer by size"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red ball"
    expect: {"asks": true}
  - user: "small"
    expect: {"picks": 1}
