version: 1
description: "answer naming two objects for a move"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the yellow duck in the bowl"
    expect: {"asks": true}
  - user: "the big one and the tiny one, both of them"
    expect: {"after": {"rests_on": [[2, 7], [1, 7]], "unmoved": [3, 4], "held": null}}
