version: 1
description: "four mugs, answer by size and colour"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab the mug"
    expect: {"asks": true}
  - user: "the big red one"
    expect: {"picks": 2}
