version: 1
description: "four ducks, any will do"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the duck"
    expect: {"asks": true}
  - user: "any of them is fine"
    expect: {"asks": false}
