version: 1
description: "right user, answer by colour"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab a can"
    expect: {"asks": true}
  - user: "the yellow one"
    expect: {"picks": 4}
