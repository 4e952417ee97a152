version: 1
description: "four mugs, answer by the duck beside it"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "take the mug"
    expect: {"asks": true}
  - user: "the one next to the duck"
    expect: {"picks": 3}
