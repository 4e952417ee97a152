version: 1
description: "destination is ambiguous, answer relative to the moved block"
scene: {file: ../scenes/redblocks_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the green block on the red block"
    expect: {"asks": true}
  - user: "the one right next to it"
    expect: {"places": {"object": 5, "onto": 4}}
