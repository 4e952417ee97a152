version: 1
description: "four mugs, person does not care"
scene: {file: ../scenes/mugs_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the mug"
    expect: {"asks": true}
  - user: "whichever, doesnt matter"
    expect: {"asks": false}
