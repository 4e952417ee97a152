version: 1
description: >
  Heuristic policy over three mugs: "the left one" (the user's left) answers a question by
  description; once a "no" leaves two candidates, "the other one" means the one not
  asked about.
scene: {file: scenes/mugs.json}
grounder: adcg
policy: heuristic
turns:
  - user: pick up the mug
    expect: {asks: true, says: "red mug"}
  - user: the left one
    expect: {picks: 3}
  - user: put it back
    expect: {places: {object: 3, near: [0.45, -0.22]}}
  - user: pick up the mug
    expect: {asks: true, says: "red mug"}
  - user: "no"
    expect: {asks: true, says: "blue mug"}
  - user: the other one
    expect: {picks: 3}
