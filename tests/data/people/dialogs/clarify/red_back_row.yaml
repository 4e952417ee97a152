version: 1
description: "four red blocks, answer by row and neighbour"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red block"
    expect: {"asks": true}
  - user: "the one in the back row, next to the green one"
    expect: {"picks": 4}
