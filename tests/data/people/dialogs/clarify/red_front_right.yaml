version: 1
description: "four red blocks, terse answer by row and side"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red block"
    expect: {"asks": true}
  - user: "front row on the right"
    expect: {"picks": 3}
