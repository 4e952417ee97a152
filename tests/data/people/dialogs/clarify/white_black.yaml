version: 1
description: "five mugs, answer by colour"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "the black one"
    expect: {"picks": 4}
