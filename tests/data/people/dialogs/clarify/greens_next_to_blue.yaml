version: 1
description: "answer by the blue block beside it"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the green block"
    expect: {"asks": true}
  - user: "the one next to the blue block"
    expect: {"picks": 2}
