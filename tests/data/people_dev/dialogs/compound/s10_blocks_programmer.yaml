version: 1
description: programmer voice, two rows of blocks (user at the robot's right); then-chain tower of three, what's beneath, put one back, swap, count a row
scene: {file: scenes/s10_blocks_right.json}
grounder: auto
policy: pomdp
turns:
  - user: take the blue block from the back row and put it on the red block in the front row, then put the yellow block on top of that. basically a 3-high tower
    expect: {places: [{object: 5, onto: 2}, {object: 3, onto: 5}], after: {rests_on: [[5, 2], [3, 5]], unmoved: [1, 2, 4, 6, 7, 8, 9], held: null}}
  - user: what's directly beneath the yellow block now?
    expect: {asks: false, says: blue}
  - user: ok put the yellow one back where it was
    expect: {after: {unmoved: [3], on_table: [3], rests_on: [[5, 2]], held: null}}
  - user: swap the big blue block and the orange one
    expect: {after: {left_of: [[8, 9]], moved: [8, 9], unmoved: [1, 2, 3, 4, 6, 7], held: null}}
  - user: how many blocks are in the back row now? (just the count)
    expect: {asks: false, says: "3"}
