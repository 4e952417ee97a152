version: 1
description: >
  Collective goals and structures: "stack the red blocks" builds a tower, largest at the
  bottom; "on the tower" is on its top block; questions about what is under and on a block;
  "take the tower apart" puts each block on the table.
scene: {file: scenes/plans_blocks.json}
grounder: auto
policy: pomdp
turns:
  - user: stack the red blocks
    expect: {after: {rests_on: [[2, 1], [3, 2]], on_table: [1], held: null, unmoved: [4, 5, 6, 7, 8, 9]}}
  - user: put the blue block on the tower
    expect: {places: {object: 4, onto: 3}, after: {rests_on: [[4, 3]]}}
  - user: what's under the blue block?
    expect: {says: "small red block (3) is under"}
  - user: how many blocks are on the large red block?
    expect: {says: "medium red block (2)"}
  - user: take the tower apart
    expect: {says: "I'll make 3 moves", after: {on_table: [1, 2, 3, 4], held: null}}
