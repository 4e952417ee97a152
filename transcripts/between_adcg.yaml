version: 1
description: >
  "Between" in ADCG: "the red block and the blue block" grounds to one abstract symbol, the
  pair of the two conjuncts' objects, and "between" relates a block to that pair (near the
  segment joining them, its projection inside it). Two blocks lie between the large red and the
  blue block, so the dialog asks which; "the two green blocks" is a plural pair with only the
  blue block between them. The joint search reads "the red block" as the large one (the small
  red block has nothing between it and the blue one).
scene: {file: scenes/blocks_six.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the block between the red block and the blue block
    expect: {asks: true, grounder: adcg}
  - user: the small red one
    expect: {picks: 3}
  - user: put it back
    expect: {places: {object: 3, near: [0.62, 0.0]}}
  - user: grab the cube in between the big red block and the blue one
    expect: {asks: true}
  - user: the green one
    expect: {picks: 4}
  - user: put it back
  - user: pick up the block between the two green blocks
    expect: {picks: 2, grounder: adcg}
