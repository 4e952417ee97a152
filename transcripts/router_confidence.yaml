version: 1
description: >
  No rule applies to "the green can" in a mixed scene: both grounders are asked and the
  calibrated confidence decides; either way the right object comes up.
scene: {file: scenes/kitchen.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the green can
    expect: {picks: 8}
  - user: put it on the table
    expect: {places: {object: 8, near: [0.35, -0.3]}}
  - user: point at the red block
    expect: {says: "red block (6)"}
