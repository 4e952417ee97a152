version: 1
description: "a child moving blocks between towers, asking about them, handing blocks over"
scene: {file: scenes/towers.json}
grounder: auto
policy: pomdp
turns:
  - user: can u take the top block off the blue one and put it on the table by the orange one
    expect: {after: {next_to: [[3, 6]], on_table: [3], unmoved: [1, 2, 6]}}
  - user: now put the blue one on the white one
    expect: {places: {object: 2, onto: 5}, after: {rests_on: [[2, 5]]}}
  - user: how many blocks are in the tower with the yellow one
    expect: {says: "3"}
  - user: put it back
    expect: {after: {unmoved: [2], rests_on: [[2, 1]]}}
  - user: give me the purple block
    expect: {after: {moved: [7], held: null}}
  - user: do the same with the black one
    expect: {after: {moved: [8], held: null, in_front_of: [[8, 6]]}}
