version: 1
description: "three yellow ducks, answer with the middle size"
scene: {file: ../scenes/ducks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: "grab the yellow duck pls"
    expect: {"asks": true}
  - user: "the medium sized one"
    expect: {"picks": 3}
