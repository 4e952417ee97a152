version: 1
description: "answer with both for a move"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the ball in the bowl"
    expect: {"asks": true}
  - user: "both red ones"
    expect: {"after": {"rests_on": [[1, 5], [2, 5]], "unmoved": [3, 4], "held": null}}
