version: 1
description: >
  Places: next to, left of (the user's left), in front of (toward the user), a table
  region, and "put it back".
scene: {file: scenes/blocks_six.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the blue block
    expect: {picks: 2}
  - user: put it to the left of the large green block
    expect: {places: {object: 2, near: [0.38, -0.085]}}
  - user: move the yellow block next to the large red block
    expect: {picks: 5}
  - user: pick up the yellow block
  - user: put it in front of the large red block
    expect: {places: {object: 5, near: [0.585, 0.15]}}
  - user: pick up the small green block
    expect: {picks: 6}
  - user: put it back
    expect: {places: {object: 6, near: [0.4, -0.26]}}
  - user: move the small red block to the right side of the table
    expect: {picks: 3, says: "down on the right"}
