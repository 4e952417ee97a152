version: 1
description: "two red mugs in a put command, answer by size"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the red mug in the bowl"
    expect: {"asks": true}
  - user: "the big one"
    expect: {"after": {"rests_on": [[2, 6]], "unmoved": [1], "held": null}}
