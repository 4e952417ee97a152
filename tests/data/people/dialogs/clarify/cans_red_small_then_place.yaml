version: 1
description: "answer plus a place command"
scene: {file: ../scenes/cans_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the red can"
    expect: {"asks": true}
  - user: "the small one, then put it next to the yellow can"
    expect: {"after": {"next_to": [[2, 4]], "unmoved": [1, 4], "held": null}}
