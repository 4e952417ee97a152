version: 1
description: "left user, plain colour correction"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up a ball"
    expect: {"asks": true}
  - user: "no, the blue one"
    expect: {"picks": 3}
