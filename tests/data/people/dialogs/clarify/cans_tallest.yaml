version: 1
description: "right user, answer by height"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "Could you pick up the can?"
    expect: {"asks": true}
  - user: "The tallest one, please."
    expect: {"picks": 1}
