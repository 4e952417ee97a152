version: 1
description: "cans, answer by the mug beside it"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up teh can"
    expect: {"asks": true}
  - user: "the one nxt to the mug"
    expect: {"picks": 2}
