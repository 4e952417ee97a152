version: 1
description: student facing the robot pairing up two rows of blocks, then rearranging and asking what is where
scene: {file: scenes/rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: put each block in the front row on top of the block right behind it
    expect:
      after: {rests_on: [[5, 1], [6, 2], [7, 3], [8, 4]], unmoved: [1, 2, 3, 4, 9], held: null}
  - user: how many blocks are still sitting on the table itself?
    expect: {says: "5", after: {on_table: [1, 2, 3, 4, 9]}}
  - user: take the green block off the red one and put it on the black one, then put the yellow one that's on the blue on top of it
    expect:
      places: [{object: 5, onto: 9}, {object: 7, onto: 5}]
      after: {rests_on: [[5, 9], [7, 5], [6, 2], [8, 4]], on_table: [1, 3], held: null}
  - user: what's on top of the green block in the back row?
    expect: {says: "red", after: {rests_on: [[6, 2]]}}
  - user: move that red one back to where it started
    expect:
      after: {unmoved: [6], on_table: [6], held: null}
