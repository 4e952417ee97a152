version: 1
description: "Voice: an eight-year-old, misspellings, no capitals. Size-ordered tower, stacking in order, count, tower as destination, put it back."
scene: {file: scenes/blocks_right.json}
grounder: auto
policy: pomdp
turns:
  - user: make a tower out of the 3 green ones with the bigest at the botom
    expect: {after: {on_table: [3], rests_on: [[2, 3], [1, 2]], unmoved: [3, 4, 5, 6, 7, 8]}}
  - user: now put the big red one on the blue one and the littel red one on top of that
    expect: {after: {rests_on: [[4, 5], [6, 4]], unmoved: [5]}}
  - user: how many blocks r in the green tower
    expect: {says: "3"}
  - user: put the purple one on top of the green tower
    expect: {after: {rests_on: [[8, 1], [1, 2]]}}
  - user: take it off agen and put it back
    expect: {after: {unmoved: [8], on_table: [8], rests_on: [[1, 2], [2, 3]]}}
