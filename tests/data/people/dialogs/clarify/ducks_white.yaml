version: 1
description: "four ducks, answer by colour"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up duck"
    expect: {"asks": true}
  - user: "white"
    expect: {"picks": 4}
