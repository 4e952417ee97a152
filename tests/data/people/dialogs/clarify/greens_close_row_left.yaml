version: 1
description: "left user, answer by row and leftmost"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab the green block"
    expect: {"asks": true}
  - user: "the one in the close row, furthest left"
    expect: {"picks": 2}
