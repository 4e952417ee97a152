version: 1
description: "four red blocks, answer by row and side"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up a red block"
    expect: {"asks": true}
  - user: "the left one in the front row. thanks!"
    expect: {"picks": 1}
