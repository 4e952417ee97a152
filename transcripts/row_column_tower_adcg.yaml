version: 1
description: >
  Structures, ordinals and counts route to ADCG: the middle block of the row, the top of
  the tower, the second block in the column (the mixed generator records the truth).
scene: {generator: mixed, seed: 1, objects: 10}
grounder: auto
policy: pomdp
turns:
  - user: pick up the middle block in the row
    expect: {picks: 5, grounder: adcg}
  - user: put it back
    expect: {places: {object: 5, near: [0.54, -0.02]}}
  - user: take the top block of the tower
    expect: {picks: 8, grounder: adcg}
  - user: put it on the orange block
    expect: {places: {object: 8, onto: 3}}
  - user: pick up the second block in the column
    expect: {picks: 1, grounder: adcg}
  - user: put it back
  - user: pick up the last block in the row of five
    expect: {picks: 6, grounder: adcg}
