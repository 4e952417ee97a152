version: 1
description: "two red blocks as destination, answer with right"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the small duck on the red block"
    expect: {"asks": true}
  - user: "the one on the right"
    expect: {"places": {"object": 1, "onto": 5}}
