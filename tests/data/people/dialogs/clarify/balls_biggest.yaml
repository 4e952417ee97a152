version: 1
description: "left user, answer by size"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the ball"
    expect: {"asks": true}
  - user: "the biggest one"
    expect: {"picks": 2}
