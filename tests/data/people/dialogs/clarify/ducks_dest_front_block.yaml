version: 1
description: "two red blocks as destination, answer with front"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the white duck on the red block"
    expect: {"asks": true}
  - user: "the one in front"
    expect: {"places": {"object": 4, "onto": 6}}
