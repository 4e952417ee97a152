version: 1
description: >
  The grounder forced for the whole conversation: neural even on a block scene, then ADCG
  after a settings change (the TUI's /grounder adcg).
scene: {file: scenes/blocks_six.json}
grounder: neural
policy: pomdp
turns:
  - user: pick up the yellow block
    expect: {picks: 5, grounder: neural}
  - user: put it down
    expect: {places: {object: 5, near: [0.64, 0.22]}}
  - set: {grounder: adcg}
  - user: pick up the blue block
    expect: {picks: 2, grounder: adcg}
