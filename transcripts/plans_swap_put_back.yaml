version: 1
description: >
  "swap A and B": A goes aside, B to where A stood, A to where B stood (said first: three
  moves). undo takes all three back; "put it
  back" while holding a block taken from a tower puts it back on the tower.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: swap the yellow block and the blue mug
    expect: {says: "I'll make 3 moves", after: {moved: [7, 9], held: null, unmoved: [1, 2, 3, 4, 5, 6, 8]}}
  - user: undo
    expect: {says: "Undone the whole command (3 moves)", after: {unmoved: [7, 9], held: null}}
  - user: put the red block on the large red block
    expect: {asks: true}
  - user: the medium one
    expect: {places: {object: 2, onto: 1}}
  - user: pick up the medium red block
    expect: {picks: 2}
  - user: put it back
    expect: {places: {object: 2, onto: 1}, after: {rests_on: [[2, 1]], held: null}}
