version: 1
description: >
  A block scene goes to ADCG; a pick, a stack onto another block, and the map after each.
scene: {file: scenes/blocks_six.json}
grounder: auto
policy: pomdp
turns:
  - user: pick up the blue block
    expect: {picks: 2, grounder: adcg, says: "picked up the medium blue block (2)"}
  - user: put it on the yellow block
    expect: {places: {object: 2, onto: 5}, says: "on the medium yellow block (5)"}
  - user: grab the large green block
    expect: {picks: 4}
  - user: put it down
    expect: {places: {object: 4, near: [0.38, 0.0]}}
