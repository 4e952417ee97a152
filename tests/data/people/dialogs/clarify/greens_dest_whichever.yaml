version: 1
description: "ambiguous destination, person does not care"
scene: {file: ../scenes/greens_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the black block next to the green block"
    expect: {"asks": true}
  - user: "whichever"
    expect: {"asks": false}
