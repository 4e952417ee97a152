version: 1
description: "behind user: two moves in one line, undo, put something down near me"
scene: {file: ../scenes/kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "put the white mug next to the red mug and the duck next to the blue mug"
    expect: {"after": {"next_to": [[3, 1], [4, 2]], "unmoved": [1, 2], "held": null}}
  - user: "undo that"
    expect: {"after": {"unmoved": [1, 2, 3, 4], "held": null}}
  - user: "put the pink ball down near me"
    expect: {"after": {"in_front_of": [[8, 6], [8, 3]], "moved": [8], "held": null}}
