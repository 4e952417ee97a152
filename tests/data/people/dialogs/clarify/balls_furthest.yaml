version: 1
description: "left user, answer by far"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "could you pick up the ball please?"
    expect: {"asks": true}
  - user: "oh sorry, I meant the one furthest away from me"
    expect: {"picks": 4}
