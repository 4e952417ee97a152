version: 1
description: "four green blocks, answer by size"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the green block"
    expect: {"asks": true}
  - user: "hmm, the biggest one I suppose"
    expect: {"picks": 6}
