version: 1
description: "two red mugs, answer with front"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red mug"
    expect: {"asks": true}
  - user: "no, the one in front"
    expect: {"picks": 2}
