version: 1
description: "three yellow ducks, size plus place"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "pick up the yellow duck"
    expect: {"asks": true}
  - user: "the little one at the back"
    expect: {"picks": 1}
