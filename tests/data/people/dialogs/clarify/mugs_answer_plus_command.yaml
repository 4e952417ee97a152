version: 1
description: "answer and a follow-on command in one line"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "the green one, and put it next to the duck"
    expect: {"after": {"next_to": [[4, 5]], "unmoved": [1, 2, 3], "held": null}}
