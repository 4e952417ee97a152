version: 1
description: "four mugs, answer by size"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "the small one"
    expect: {"picks": 1}
