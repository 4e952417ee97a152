version: 1
description: >
  Follow-ups: "it" and "that one" are the last object talked about; "show me" points.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: show me the orange ball
    expect: {says: "small orange ball (7)"}
  - user: pick that one up
    expect: {picks: 7}
  - user: put it next to the duck
    expect: {places: {object: 7, near: [0.62, 0.214]}}
  - user: what do you see
    expect: {says: "I can see"}
  - user: help
    expect: {says: "pick up"}
