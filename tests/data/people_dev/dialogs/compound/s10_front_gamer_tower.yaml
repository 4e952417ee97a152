version: 1
description: gamer voice, blocks row and tower (user in front); count, stack on the tower, do the same, undo, top-of-tower question, move to end of row
scene: {file: scenes/s10_blocks_front.json}
grounder: auto
policy: pomdp
turns:
  - user: ok first q, how many blocks are in the row
    expect: {asks: false, says: "4", after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]}}
  - user: grab the pink one and slap it on top of the tower
    expect: {places: {object: 9, onto: 7}, after: {rests_on: [[9, 7]], held: null, unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 10]}}
  - user: gg. now do the same with the purple block
    expect: {places: {object: 8, onto: 9}, after: {rests_on: [[8, 9], [9, 7]], held: null}}
  - user: nah undo that
    expect: {after: {unmoved: [8], on_table: [8], rests_on: [[9, 7]], held: null}}
  - user: whats on top of the tower rn
    expect: {asks: false, says: pink, after: {rests_on: [[9, 7]]}}
  - user: ok take the top one off n put it at the left end of the row
    expect: {after: {on_table: [9], left_of: [[9, 1]], next_to: [[9, 1]], unmoved: [1, 2, 3, 4, 5, 6, 7, 8], held: null}}
