version: 1
description: "left user, answer by distance"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "Please pick up the ball."
    expect: {"asks": true}
  - user: "The one nearest to me, please."
    expect: {"picks": 1}
