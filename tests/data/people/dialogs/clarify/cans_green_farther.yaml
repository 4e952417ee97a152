version: 1
description: "two green cans, answer by distance from the person"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the green can"
    expect: {"asks": true}
  - user: "the one farther from me"
    expect: {"picks": 5}
