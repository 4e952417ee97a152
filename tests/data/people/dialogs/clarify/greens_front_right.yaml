version: 1
description: "left user, answer by row and side"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up a green block"
    expect: {"asks": true}
  - user: "front row, the one on the right"
    expect: {"picks": 1}
