version: 1
description: "four mugs, answer by distance to the person"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "can you pick up a mug for me"
    expect: {"asks": true}
  - user: "the one closest to me please"
    expect: {"picks": 4}
