version: 1
description: lab technician voice, numbered blocks (user at the robot's left); two swaps reversing a row, count right of, bowl then where the other was, put back, closest question
scene: {file: scenes/s10_workshop_left.json}
grounder: auto
policy: pomdp
turns:
  - user: Reverse the row, please. Swap block 1 with block 4, and block 2 with block 3.
    expect: {after: {left_of: [[4, 3], [3, 2], [2, 1]], moved: [1, 2, 3, 4], unmoved: [5, 6, 7, 8, 9, 10], held: null}}
  - user: How many blocks are to the right of block 3 now?
    expect: {asks: false, says: "2"}
  - user: Put the white ball into the bowl, then put the black ball where the white one was.
    expect: {places: [{object: 8, onto: 7}, {object: 9, near: [0.62, -0.20]}], after: {rests_on: [[8, 7]], held: null}}
  - user: Now put the black ball back where it was.
    expect: {after: {unmoved: [9], rests_on: [[8, 7]], held: null}}
  - user: Which numbered block is closest to the brown mug?
    expect: {asks: false, says: "1"}
