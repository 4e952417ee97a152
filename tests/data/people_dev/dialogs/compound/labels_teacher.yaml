version: 1
description: "Voice: primary-school maths teacher, careful and explicit. Numbered blocks stacked in sequence, do-the-same into a bowl, put one back, count."
scene: {file: scenes/labels_left.json}
grounder: auto
policy: pomdp
turns:
  - user: Please put block 2 on block 4, and then block 3 on top of block 2.
    expect: {after: {rests_on: [[2, 4], [3, 2]], unmoved: [1, 4, 5, 9]}}
  - user: Which number is on the block at the top of that stack?
    expect: {says: "3"}
  - user: Now put block 1 in the bowl. Then do the same with block 5.
    expect: {after: {rests_on: [[1, 6], [5, 6]], unmoved: [6, 7, 8, 9]}}
  - user: Take block 5 back out and put it where it was before.
    expect: {after: {unmoved: [5], on_table: [5], rests_on: [[1, 6]]}}
  - user: How many blocks are in the bowl now?
    expect: {says: "1"}
