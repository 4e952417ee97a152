version: 1
description: student facing the robot stacking odd-numbered blocks, using the row's end, undoing, and moving a stack's top
scene: {file: scenes/numbers_front.json}
grounder: auto
policy: pomdp
turns:
  - user: put 1, 3 and 5 in a stack on top of 6, with 1 at the bottom
    expect:
      places: [{object: 1, onto: 6}, {object: 3, onto: 1}, {object: 5, onto: 3}]
      after: {rests_on: [[1, 6], [3, 1], [5, 3]], unmoved: [6, 2, 4], held: null}
  - user: how many blocks are to the left of block 4 now?
    expect: {says: "1", after: {rests_on: [[5, 3]]}}
  - user: take the pink block off the black tower and put it at the left end of the row
    expect:
      after: {left_of: [[9, 2]], on_table: [9], rests_on: [[8, 7]], held: null}
  - user: then stack the purple one on it
    expect:
      places: {object: 8, onto: 9}
      after: {rests_on: [[8, 9]], on_table: [7, 9], held: null}
  - user: undo that
    expect:
      after: {rests_on: [[8, 7]], unmoved: [8], on_table: [9], held: null}
  - user: ok, put the top block of the tall stack next to the mug
    expect:
      after: {next_to: [[5, 10]], on_table: [5], rests_on: [[3, 1]], held: null}
