version: 1
description: "four red blocks, answer by size"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red block"
    expect: {"asks": true}
  - user: "the big one"
    expect: {"picks": 7}
