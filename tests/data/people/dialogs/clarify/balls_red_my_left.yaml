version: 1
description: "two red balls, answer with my left"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red ball"
    expect: {"asks": true}
  - user: "the one on my left"
    expect: {"picks": 2}
