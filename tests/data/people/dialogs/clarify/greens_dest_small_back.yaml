version: 1
description: "ambiguous destination, answer size and row"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "stack the blue block on the green block"
    expect: {"asks": true}
  - user: "the small one in the back row"
    expect: {"places": {"object": 3, "onto": 4}}
