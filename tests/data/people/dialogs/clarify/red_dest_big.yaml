version: 1
description: "destination is ambiguous, answer by size"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the blue block on the red block"
    expect: {"asks": true}
  - user: "oh, the big one"
    expect: {"places": {"object": 2, "onto": 7}}
