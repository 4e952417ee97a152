version: 1
description: "two red mugs, answer by left/right"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "get the red mug"
    expect: {"asks": true}
  - user: "the one on the left"
    expect: {"picks": 1}
