version: 1
description: "a teacher at the robot's left side reorganising a row of blocks in full sentences"
scene: {file: scenes/row.json}
grounder: auto
policy: pomdp
turns:
  - user: Please take the blue block out of the row and put it on the orange block, then put the black block in the gap it leaves.
    expect: {after: {rests_on: [[2, 8]], moved: [7], right_of: [[7, 1]], left_of: [[7, 3]]}}
  - user: How many blocks are in the row now?
    expect: {says: "4"}
  - user: Now stack both yellow blocks on the red one at the left end, the one nearer to me first.
    expect: {after: {rests_on: [[5, 1], [6, 5]]}}
  - user: What's directly under the top yellow block?
    expect: {says: "yellow"}
  - user: Put the green block on the blue one, then put the purple one on top of the green one.
    expect: {after: {rests_on: [[4, 2], [3, 4], [2, 8]]}}
  - user: Put the purple block back where it was, please.
    expect: {after: {unmoved: [3], rests_on: [[4, 2]]}}
