version: 1
description: "ambiguous destination, answer relative to the moved block"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the red block on the green one"
    expect: {"asks": true}
  - user: "the one on its left"
    expect: {"places": {"object": 5, "onto": 6}}
