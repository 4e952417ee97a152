version: 1
description: careful engineer building on the numbered row, then restoring the pink block and moving two blocks past the tower
scene: {file: scenes/numbers_front.json}
grounder: auto
policy: pomdp
turns:
  - user: Place block 2 on block 5, then put block 4 on top of block 2.
    expect:
      places: [{object: 2, onto: 5}, {object: 4, onto: 2}]
      after: {rests_on: [[2, 5], [4, 2]], held: null}
  - user: Next, take the pink block off the tower and set it on top of 4.
    expect:
      places: {object: 9, onto: 4}
      after: {rests_on: [[9, 4], [4, 2], [2, 5]], on_table: [7], held: null}
  - user: How many blocks are stacked on block 5 at this point?
    expect: {says: "3", after: {rests_on: [[9, 4]]}}
  - user: Actually, put the pink one back where it came from.
    expect:
      places: {object: 9, onto: 8}
      after: {rests_on: [[9, 8], [8, 7]], unmoved: [9, 7, 8], held: null}
  - user: Now move blocks 1 and 3 over to the right of the tower, both flat on the table.
    expect:
      after: {right_of: [[1, 7], [3, 7]], on_table: [1, 3], moved: [1, 3], unmoved: [6, 10], held: null}
