version: 1
description: "ambiguous object in a place command, answer by colour"
scene: {file: ../scenes/balls_left.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the ball next to the teddy"
    expect: {"asks": true}
  - user: "the green one"
    expect: {"after": {"next_to": [[4, 6]], "unmoved": [1, 2, 3, 6], "held": null}}
