version: 1
description: "answer plus command"
scene: {file: ../scenes/whitemugs_right.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the white mug"
    expect: {"asks": true}
  - user: "the dad one, and put it next to the teddy"
    expect: {"after": {"next_to": [[1, 7]], "unmoved": [2, 7], "held": null}}
