version: 1
description: "left user, answer far and right"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "take the green block"
    expect: {"asks": true}
  - user: "far one, on the right"
    expect: {"picks": 4}
