version: 1
description: "three yellow ducks, answer by size"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "Pick up the yellow duck."
    expect: {"asks": true}
  - user: "The large one."
    expect: {"picks": 2}
