version: 1
description: >
  POMDP clarification over three mugs with yes/no answers only: each "no" moves the
  belief (p(yes | other object) = 0.01), and with one candidate left it picks without
  asking again.
scene: {file: scenes/mugs.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the mug
    expect: {asks: true, says: "red mug"}
  - user: nope
    expect: {asks: true, says: "blue mug"}
  - user: "no"
    expect: {picks: 3}
  - user: put it down
    expect: {places: {object: 3, near: [0.45, -0.22]}}
