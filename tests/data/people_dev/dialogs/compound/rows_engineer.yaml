version: 1
description: careful engineer facing the robot building an ordered tower from the front row, then undoing part of it
scene: {file: scenes/rows_front.json}
grounder: auto
policy: pomdp
turns:
  - user: Stack the front row on the black block, going from left to right - the leftmost block goes on first.
    expect:
      places: [{object: 5, onto: 9}, {object: 6, onto: 5}, {object: 7, onto: 6}, {object: 8, onto: 7}]
      after: {rests_on: [[5, 9], [6, 5], [7, 6], [8, 7]], unmoved: [1, 2, 3, 4, 9], held: null}
  - user: How many blocks are in that tower now, counting the black one?
    expect: {says: "5", after: {rests_on: [[8, 7]]}}
  - user: Take the top two blocks off the tower and return them to where they started.
    expect:
      after: {unmoved: [7, 8], on_table: [7, 8], rests_on: [[6, 5], [5, 9]], held: null}
  - user: Finally, swap the green block and the yellow block in the back row.
    expect:
      after: {left_of: [[4, 2], [4, 3]], right_of: [[2, 3]], moved: [2, 4], unmoved: [1, 3], held: null}
